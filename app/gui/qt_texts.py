"""Qt's own widget texts that Qt's Russian catalogue lacks in this Qt version.

The file dialog's form says "&Look in:" and "Files of &type:" (with their accelerators), while
``qtbase_ru.qm`` still translates the older "Look in:" and "Files of type:"; in Russian the two
labels stayed English. Listed here, lupdate puts them into our catalogue under Qt's own context,
and Qt finds them there after its own catalogue.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP

QT_TEXTS = (
    QT_TRANSLATE_NOOP("QFileDialog", "&Look in:"),
    QT_TRANSLATE_NOOP("QFileDialog", "Files of &type:"),
)
