"""A number field that takes typing as typed: the value is committed once, when the edit is
finished (Enter or leaving the field), and a decimal comma is a decimal separator in every
language (``5,7`` is 5.7, never 57 read with a thousands separator)."""

from __future__ import annotations

from PySide6.QtCore import QLocale, QSignalBlocker, Signal
from PySide6.QtWidgets import QDoubleSpinBox


class NumberBox(QDoubleSpinBox):
    """``committed(value)`` once per finished edit (and per arrow step or wheel turn).

    keyboardTracking is off, so the value does not follow each keystroke: typing ``190.12``
    would otherwise pass through 1, 19, 190 and re-solve (and be rewritten) at each step.
    """

    committed = Signal(float)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setKeyboardTracking(False)
        self.setLocale(QLocale())
        self.valueChanged.connect(self._changed)

    def setLocale(self, locale) -> None:  # noqa: N802 - Qt's name
        locale.setNumberOptions(QLocale.NumberOption.OmitGroupSeparator
                                | QLocale.NumberOption.RejectGroupSeparator)
        super().setLocale(locale)

    def _decimal_point(self) -> str:
        return self.locale().decimalPoint()

    def _normal(self, text: str) -> str:
        point = self._decimal_point()
        return text.replace(",", point).replace(".", point)

    def validate(self, text, pos):
        fixed = self._normal(text)
        result = super().validate(fixed, pos)
        state = result[0] if isinstance(result, tuple) else result
        return state, fixed, pos

    def valueFromText(self, text):  # noqa: N802 - Qt's name
        return super().valueFromText(self._normal(text))

    def set_quietly(self, value: float) -> None:
        """Show ``value`` without announcing it; never while the person is typing in the field,
        where it would overwrite what is being typed."""
        if self.hasFocus() and abs(self.value() - value) < 0.5 * 10 ** -self.decimals():
            return
        with QSignalBlocker(self):
            self.setValue(value)

    def _changed(self, value: float) -> None:
        self.committed.emit(float(value))

