<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU">
<context>
    <name>AboutDialog</name>
    <message>
        <location filename="../../app/gui/about_dialog.py" line="26"/>
        <source>About PhotoTheo</source>
        <translation>О программе PhotoTheo</translation>
    </message>
    <message>
        <location filename="../../app/gui/about_dialog.py" line="27"/>
        <source>&lt;b&gt;PhotoTheo %1&lt;/b&gt;&lt;p&gt;Angular elements of exterior orientation (α, ω, κ) of phototheodolite images from measured control directions, by iterative least squares (after E. I. Smirnov, 1987).&lt;/p&gt;&lt;p&gt;For a bug report, copy the versions and folders below:&lt;/p&gt;</source>
        <translation>&lt;b&gt;PhotoTheo %1&lt;/b&gt;&lt;p&gt;Угловые элементы внешнего ориентирования (α, ω, κ) фототеодолитных снимков по измеренным корректурным направлениям, итеративным методом наименьших квадратов (по Е. И. Смирнову, 1987).&lt;/p&gt;&lt;p&gt;Для сообщения об ошибке скопируйте версии и папки, приведённые ниже:&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../../app/gui/about_dialog.py" line="39"/>
        <source>Copy</source>
        <translation>Копировать</translation>
    </message>
    <message>
        <location filename="../../app/gui/about_dialog.py" line="65"/>
        <source>No usable home folder: PhotoTheo keeps its data under %1</source>
        <translation>Нет доступной домашней папки: PhotoTheo хранит свои данные в %1</translation>
    </message>
</context>
<context>
    <name>CoordinatesModel</name>
    <message>
        <location filename="../../app/gui/coordinates_table.py" line="49"/>
        <source>No station observes a point of this name: its coordinates are not used</source>
        <translation>Ни одна станция не наблюдает точку с этим именем: её координаты не используются</translation>
    </message>
    <message>
        <location filename="../../app/gui/coordinates_table.py" line="64"/>
        <location filename="../../app/gui/coordinates_table.py" line="97"/>
        <source>Point</source>
        <translation>Точка</translation>
    </message>
    <message>
        <location filename="../../app/gui/coordinates_table.py" line="64"/>
        <source>%1, m</source>
        <translation>%1, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/coordinates_table.py" line="96"/>
        <source>%1 in row %2 of the coordinates</source>
        <translation>%1 в строке %2 координат</translation>
    </message>
    <message>
        <location filename="../../app/gui/coordinates_table.py" line="103"/>
        <source>row inserted into the coordinates</source>
        <translation>строка вставлена в координаты</translation>
    </message>
    <message>
        <location filename="../../app/gui/coordinates_table.py" line="109"/>
        <source>row deleted from the coordinates</source>
        <translation>строка удалена из координат</translation>
    </message>
</context>
<context>
    <name>CoordinatesView</name>
    <message>
        <location filename="../../app/gui/coordinates_table.py" line="171"/>
        <source>Add control point</source>
        <translation>Добавить опорную точку</translation>
    </message>
    <message>
        <location filename="../../app/gui/coordinates_table.py" line="172"/>
        <source>Delete row</source>
        <translation>Удалить строку</translation>
    </message>
</context>
<context>
    <name>DropOpen</name>
    <message>
        <location filename="../../app/gui/drop.py" line="66"/>
        <source>Opened %1; one file is opened at a time, the other %2 were not</source>
        <translation>Открыт %1; файлы открываются по одному, остальные (%2) не открыты</translation>
    </message>
</context>
<context>
    <name>FieldBookTableModel</name>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="72"/>
        <source>Kind</source>
        <translation>Вид</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="71"/>
        <source>u (px)</source>
        <translation>u (пикс.)</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="72"/>
        <source>v (px)</source>
        <translation>v (пикс.)</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="70"/>
        <source>Point</source>
        <extracomment>an edit of this station&apos;s table, as an undoable command row → (λ, β) computed from the point&apos;s coordinates (§10): shown, not editable</extracomment>
        <translation>Точка</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="70"/>
        <source>x (mm)</source>
        <translation>x (мм)</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="71"/>
        <source>z (mm)</source>
        <translation>z (мм)</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="71"/>
        <source>Use</source>
        <translation>Исп.</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="120"/>
        <source>Use this point in the solution</source>
        <translation>Использовать точку в решении</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="141"/>
        <source>outlier: |w| = %1 &gt; 3.29</source>
        <translation>грубая ошибка: |w| = %1 &gt; 3,29</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="279"/>
        <source>this cell is empty</source>
        <translation>ячейка пуста</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="169"/>
        <source>Computed from the point&apos;s coordinates E, N, H</source>
        <translation>Вычислено по координатам точки E, N, H</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="139"/>
        <source>A new point: intersected from x, z on both images</source>
        <translation>Новая точка: засекается по x, z на обоих снимках</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_columns.py" line="153"/>
        <source>control</source>
        <extracomment>The columns of a station&apos;s typed table: the book&apos;s own, then u, v of a scan (§9) after ``use``, so that the positions of ``COLUMNS`` stay. The model&apos;s columns: those, then the point kind (control / new, §10), read off the rows. The view hides u, v while a station has no plate nor pixels, the kind while the book says nothing of coordinates: an orientation-only book looks as it always did. row → (x, z) mm derived from its u, v through the plate&apos;s interior orientation</extracomment>
        <translation>опорная</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_columns.py" line="154"/>
        <source>new</source>
        <translation>новая</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_columns.py" line="158"/>
        <source>A control point: λ, β measured or computed from E, N, H</source>
        <translation>Опорная точка: λ, β измерены или вычислены по E, N, H</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_columns.py" line="160"/>
        <source>A new point: intersected from its image coordinates</source>
        <translation>Новая точка: засечка по её координатам на снимках</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_columns.py" line="193"/>
        <source>from u, v through the interior orientation</source>
        <translation>из u, v через элементы внутреннего ориентирования</translation>
    </message>
</context>
<context>
    <name>FieldBookView</name>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="347"/>
        <source>Copy</source>
        <translation>Копировать</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="348"/>
        <source>Paste</source>
        <translation>Вставить</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="350"/>
        <source>Insert row</source>
        <translation>Вставить строку</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="351"/>
        <source>Delete rows</source>
        <translation>Удалить строки</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="353"/>
        <source>Use</source>
        <translation>Использовать</translation>
    </message>
    <message>
        <location filename="../../app/gui/fieldbook_table.py" line="354"/>
        <source>Do not use</source>
        <translation>Не использовать</translation>
    </message>
</context>
<context>
    <name>GsiImportDialog</name>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="277"/>
        <source>For direction angles like the book&apos;s (base azimuth %1), enter %2.</source>
        <translation>Для дирекционных углов, как в журнале (азимут базиса %1), введите %2.</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="195"/>
        <source>Import directions from a Leica GSI file</source>
        <translation>Импорт направлений из файла Leica GSI</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="196"/>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="197"/>
        <source>Left station (L)</source>
        <translation>Левая станция (L)</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="198"/>
        <source>Right station (R)</source>
        <translation>Правая станция (R)</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="199"/>
        <source>GSI file:</source>
        <translation>Файл GSI:</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="199"/>
        <source>Station:</source>
        <translation>Станция:</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="199"/>
        <source>Reference sight:</source>
        <translation>Начальное направление:</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="200"/>
        <source>Its direction angle:</source>
        <translation>Его дирекционный угол:</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="203"/>
        <source>empty: the base frame</source>
        <translation>пусто: система базиса</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="204"/>
        <source>Lines that were not read:</source>
        <translation>Непрочитанные строки:</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="229"/>
        <source>Open a GSI file</source>
        <translation>Открыть файл GSI</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="230"/>
        <source>Leica GSI (*.gsi *.GSI *.txt);;All files (*)</source>
        <translation>Leica GSI (*.gsi *.GSI *.txt);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="269"/>
        <source>Not an angle</source>
        <translation>Это не угол</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="271"/>
        <source>Base frame: λ counted from the normal to the base; the reference sight must be the other station.</source>
        <translation>Система базиса: λ отсчитываются от перпендикуляра к базису; начальным направлением должна быть другая станция.</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="282"/>
        <source>Direction angles: λ = Hz − Hz_ref + the reference&apos;s direction angle.</source>
        <translation>Дирекционные углы: λ = Hz − Hz_нач + дирекционный угол начального направления.</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="296"/>
        <source>Pick the reference sight: the file has no sighting of %1.</source>
        <translation>Выберите начальное направление: в файле нет наведения на %1.</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="299"/>
        <source>Nothing to import.</source>
        <translation>Импортировать нечего.</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="303"/>
        <source>%1 points: %2 new to the book, %3 differ from typed values.</source>
        <translation>Точек: %1; новых для журнала: %2; отличаются от введённых: %3.</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="305"/>
        <location filename="../../app/gui/gsi_import.py" line="316"/>
        <source>new</source>
        <translation>новая</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="306"/>
        <location filename="../../app/gui/gsi_import.py" line="320"/>
        <source>differs</source>
        <translation>отличается</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="317"/>
        <source>same</source>
        <translation>совпадает</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="319"/>
        <source>to fill</source>
        <translation>заполнить</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../../app/gui/actions.py" line="126"/>
        <source>Add &amp;new point</source>
        <translation>Добавить &amp;новую точку</translation>
    </message>
    <message>
        <location filename="../../app/gui/new_point.py" line="48"/>
        <source>new point %1</source>
        <translation>новая точка %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="106"/>
        <source>&amp;Undo %1</source>
        <translation>&amp;Отменить %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="108"/>
        <source>&amp;Redo %1</source>
        <translation>&amp;Повторить %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="116"/>
        <source>&amp;New</source>
        <translation>&amp;Создать</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="117"/>
        <source>&amp;Open…</source>
        <translation>&amp;Открыть…</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="118"/>
        <source>&amp;Save</source>
        <translation>&amp;Сохранить</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="119"/>
        <source>Save &amp;As…</source>
        <translation>Сохранить &amp;как…</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="120"/>
        <source>&amp;Import CSV/XLSX…</source>
        <translation>&amp;Импорт CSV/XLSX…</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="121"/>
        <source>Export &amp;report…</source>
        <translation>Экспорт &amp;отчёта…</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="122"/>
        <source>Import &amp;directions…</source>
        <translation>Импорт &amp;направлений…</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="123"/>
        <source>&amp;Quit</source>
        <translation>&amp;Выход</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="124"/>
        <source>&amp;Insert row</source>
        <translation>&amp;Вставить строку</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="125"/>
        <source>&amp;Delete rows</source>
        <translation>&amp;Удалить строки</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="127"/>
        <source>&amp;Solve now</source>
        <translation>&amp;Решить сейчас</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="128"/>
        <source>&amp;About PhotoTheo</source>
        <translation>&amp;О программе PhotoTheo</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="133"/>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="134"/>
        <source>&amp;Edit</source>
        <translation>&amp;Правка</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="135"/>
        <source>&amp;Solution</source>
        <translation>&amp;Решение</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="136"/>
        <source>&amp;Language</source>
        <translation>&amp;Язык</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="137"/>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="141"/>
        <source>Recent &amp;files</source>
        <translation>Последние &amp;файлы</translation>
    </message>
    <message>
        <location filename="../../app/gui/actions.py" line="142"/>
        <source>Main toolbar</source>
        <translation>Основная панель</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="90"/>
        <source>Unsaved changes</source>
        <extracomment>the document holds another book (New, Open, recovery): show it afresh written to the path; True if nothing was edited meanwhile (the window marks its undo stack clean), False if edits made during the save keep the document modified a line for the status bar</extracomment>
        <translation>Несохранённые изменения</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="91"/>
        <source>The field book has changes that are not saved. Save them?</source>
        <translation>В полевом журнале есть несохранённые изменения. Сохранить их?</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="108"/>
        <source>an unsaved field book</source>
        <translation>несохранённого полевого журнала</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="109"/>
        <source>A PhotoTheo window was not closed properly. Its recovery copy of %1, made at %2, is in %3. Restore the field book as it was then?</source>
        <translation>Окно PhotoTheo было закрыто некорректно. Его резервная копия %1, сделанная %2, находится в %3. Восстановить полевой журнал в том виде?</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="121"/>
        <location filename="../../app/gui/files.py" line="220"/>
        <source>A save is under way</source>
        <translation>Идёт сохранение</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="233"/>
        <source>Could not save %1: %2.

The previous file is intact; the changes are not saved yet.</source>
        <translation>Не удалось сохранить %1: %2.

Прежний файл не повреждён; изменения пока не сохранены.</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="114"/>
        <source>Recover unsaved work</source>
        <translation>Восстановление несохранённой работы</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="106"/>
        <source>the field book read from %1</source>
        <translation>полевого журнала, прочитанного из %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="157"/>
        <source>Open</source>
        <translation>Открыть</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="158"/>
        <source>PhotoTheo projects and field books (*.phototheo *.csv *.xlsx);;All files (*)</source>
        <translation>Проекты и полевые журналы PhotoTheo (*.phototheo *.csv *.xlsx);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="165"/>
        <source>Cannot open the file</source>
        <translation>Не удаётся открыть файл</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="191"/>
        <source>Import a field book</source>
        <translation>Импорт полевого журнала</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="192"/>
        <source>Field books (*.csv *.xlsx);;All files (*)</source>
        <translation>Полевые журналы (*.csv *.xlsx);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="207"/>
        <source>Save project</source>
        <translation>Сохранить проект</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="208"/>
        <source>PhotoTheo projects (*.phototheo)</source>
        <translation>Проекты PhotoTheo (*.phototheo)</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="229"/>
        <source>Save cancelled; the changes are not saved yet</source>
        <translation>Сохранение отменено; изменения пока не сохранены</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="237"/>
        <location filename="../../app/gui/files.py" line="240"/>
        <source>Cannot save</source>
        <translation>Не удаётся сохранить</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="251"/>
        <location filename="../../app/gui/files.py" line="265"/>
        <source>Saved %1</source>
        <translation>Сохранено: %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="259"/>
        <source>Saved %1; changes made during the save are not saved yet</source>
        <translation>Сохранено в %1; изменения, сделанные во время сохранения, пока не сохранены</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="354"/>
        <source>The window closes when the save is done</source>
        <translation>Окно закроется, когда сохранение завершится</translation>
    </message>
    <message>
        <location filename="../../app/gui/export.py" line="96"/>
        <source>Export report</source>
        <translation>Экспорт отчёта</translation>
    </message>
    <message>
        <location filename="../../app/gui/export.py" line="98"/>
        <source>PDF report (*.pdf);;HTML report (*.html);;Excel workbook (*.xlsx)</source>
        <translation>Отчёт PDF (*.pdf);;Отчёт HTML (*.html);;Книга Excel (*.xlsx)</translation>
    </message>
    <message>
        <location filename="../../app/gui/export.py" line="92"/>
        <source>Cannot export the report</source>
        <translation>Не удалось записать отчёт</translation>
    </message>
    <message>
        <location filename="../../app/gui/export.py" line="114"/>
        <source>Writing the report %1…</source>
        <translation>Запись отчёта %1…</translation>
    </message>
    <message>
        <location filename="../../app/gui/export.py" line="121"/>
        <source>Export cancelled</source>
        <translation>Экспорт отменён</translation>
    </message>
    <message>
        <location filename="../../app/gui/export.py" line="131"/>
        <source>Report written to %1</source>
        <translation>Отчёт записан: %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/autosave.py" line="83"/>
        <location filename="../../app/gui/files.py" line="305"/>
        <source>Autosave failed: %1</source>
        <translation>Автосохранение не удалось: %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/files.py" line="327"/>
        <source>Cannot recover</source>
        <translation>Не удаётся восстановить</translation>
    </message>
    <message>
        <location filename="../../app/gui/main_window.py" line="275"/>
        <source>Left station (L) — field book</source>
        <translation>Левая станция (L) — полевой журнал</translation>
    </message>
    <message>
        <location filename="../../app/gui/main_window.py" line="276"/>
        <source>Right station (R) — field book</source>
        <translation>Правая станция (R) — полевой журнал</translation>
    </message>
    <message>
        <location filename="../../app/gui/table_gestures.py" line="67"/>
        <source>paste into %1</source>
        <translation>вставка (%1)</translation>
    </message>
    <message>
        <location filename="../../app/gui/table_gestures.py" line="96"/>
        <source>use of %1 point(s)</source>
        <translation>использование точек: %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/main_window.py" line="398"/>
        <source>Solving…</source>
        <translation>Решение…</translation>
    </message>
    <message>
        <location filename="../../app/gui/solution_text.py" line="32"/>
        <source>Solved in %1 ms</source>
        <translation>Решено за %1 мс</translation>
    </message>
    <message>
        <location filename="../../app/gui/background.py" line="60"/>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <location filename="../../app/gui/background.py" line="112"/>
        <source>Reading %1…</source>
        <translation>Чтение %1…</translation>
    </message>
    <message>
        <location filename="../../app/gui/saving.py" line="53"/>
        <source>Saving %1…</source>
        <translation>Сохранение %1…</translation>
    </message>
</context>
<context>
    <name>Matching</name>
    <message>
        <location filename="../../app/gui/matching.py" line="101"/>
        <source>Find on the other &amp;plate</source>
        <translation>Найти на другом &amp;снимке</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="102"/>
        <source>Find &amp;all on the other plate</source>
        <translation>Найти &amp;все на другом снимке</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="103"/>
        <source>Accept matched points</source>
        <translation>Принять сопоставленные точки</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="123"/>
        <source>Select the row of a point measured on this plate first.</source>
        <translation>Сначала выберите строку точки, измеренной на этом снимке.</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="135"/>
        <source>Replace?</source>
        <translation>Заменить?</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="136"/>
        <source>Point %1 is already measured on plate %2. Replace it by the match?</source>
        <translation>Точка %1 уже измерена на снимке %2. Заменить её результатом сопоставления?</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="161"/>
        <source>Matching…</source>
        <translation>Сопоставление…</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="162"/>
        <source>Hide</source>
        <translation>Скрыть</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="223"/>
        <source>%1 of %2 points found on the other plate.</source>
        <translation>Найдено на другом снимке: %1 из %2 точек.</translation>
    </message>
    <message>
        <location filename="../../app/gui/matching.py" line="229"/>
        <source>%1 point(s) found on the other plate</source>
        <translation>найдено точек на другом снимке: %1</translation>
    </message>
</context>
<context>
    <name>ObjectsView</name>
    <message>
        <location filename="../../app/gui/objects_view.py" line="73"/>
        <source>Coordinate catalogue</source>
        <translation>Каталог координат</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="74"/>
        <source>Plan view</source>
        <translation>План</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="76"/>
        <source>Control coordinates</source>
        <translation>Координаты опорных точек</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="78"/>
        <source>Point</source>
        <translation>Точка</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="78"/>
        <source>Kind</source>
        <translation>Тип</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="79"/>
        <source>σE image</source>
        <translation>σE снимки</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="79"/>
        <source>σN image</source>
        <translation>σN снимки</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="80"/>
        <source>σH image</source>
        <translation>σH снимки</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="80"/>
        <source>az. a, °</source>
        <translation>д. у. a, °</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="81"/>
        <source>theod. d, m</source>
        <translation>расх. с теод., м</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="81"/>
        <source>Note</source>
        <translation>Примечание</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="83"/>
        <source>%1, m</source>
        <translation>%1, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="84"/>
        <source>σ%1, m</source>
        <translation>σ%1, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="85"/>
        <source>a, m</source>
        <translation>a, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="85"/>
        <source>b, m</source>
        <translation>b, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="90"/>
        <source>control</source>
        <translation>опорная</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="90"/>
        <source>new</source>
        <translation>новая</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="102"/>
        <source>No object points: %1</source>
        <translation>Нет точек объекта: %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="105"/>
        <source>No object points: give the stations (station_L and station_R, or base_length and base_azimuth) to intersect the points seen on both images.</source>
        <translation>Нет точек объекта: задайте станции (station_L и station_R или base_length и base_azimuth), чтобы засечь точки, видимые на обоих снимках.</translation>
    </message>
    <message>
        <location filename="../../app/gui/objects_view.py" line="117"/>
        <source>%1 of %2 points intersected; base %3 m</source>
        <translation>засечено точек: %1 из %2; базис %3 м</translation>
    </message>
</context>
<context>
    <name>PlatePanel</name>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="169"/>
        <source>Open scan…</source>
        <translation>Открыть скан…</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="170"/>
        <source>Fit</source>
        <translation>Целиком</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="171"/>
        <source>Loupe</source>
        <translation>Лупа</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="172"/>
        <source>Centre on the mark</source>
        <translation>Центрировать на марке</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="173"/>
        <source>A click finds the centre of the mark near it (sub-pixel)</source>
        <translation>Щелчок находит центр ближайшей марки (с субпиксельной точностью)</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="175"/>
        <source>Next unmeasured</source>
        <translation>Следующая неизмеренная</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="178"/>
        <source>Contrast</source>
        <translation>Контраст</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="179"/>
        <source>Per cent of the values clipped at each end</source>
        <translation>Процент значений, отсекаемых с каждого края</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="180"/>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="181"/>
        <source>What a click on the scan measures</source>
        <translation>Что измеряет щелчок по скану</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="183"/>
        <source>Point of the selected row</source>
        <translation>Точка выбранной строки</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="185"/>
        <source>Fiducial %1</source>
        <translation>Координатная метка %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="189"/>
        <source>No scan for station %1.</source>
        <translation>Для станции %1 нет скана.</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="207"/>
        <source>Open scan</source>
        <translation>Открыть скан</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="208"/>
        <source>Scans (*.tif *.tiff *.jpg *.jpeg *.png);;All files (*)</source>
        <translation>Сканы (*.tif *.tiff *.jpg *.jpeg *.png);;Все файлы (*)</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="223"/>
        <source>Opening %1…</source>
        <translation>Открывается %1…</translation>
    </message>
    <message>
        <location filename="../../app/gui/plate_panel.py" line="235"/>
        <location filename="../../app/gui/plate_panel.py" line="252"/>
        <source>Opening was cancelled.</source>
        <translation>Открытие отменено.</translation>
    </message>
</context>
<context>
    <name>PlateView</name>
    <message>
        <location filename="../../app/gui/plate_view.py" line="269"/>
        <source>residual vectors × %1</source>
        <extracomment>the scan was changed on disk under its memory map (a ScanError): the view lets it go</extracomment>
        <translation>векторы поправок × %1</translation>
    </message>
</context>
<context>
    <name>Plates</name>
    <message>
        <location filename="../../app/gui/plates.py" line="43"/>
        <source>fiducial %1 of plate %2</source>
        <translation>координатная метка %1 снимка %2</translation>
    </message>
    <message>
        <location filename="../../app/gui/plates.py" line="176"/>
        <source>Plate %1</source>
        <translation>Снимок %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/plates.py" line="198"/>
        <source>The scan %1 lies outside the folder of the field book: keep them together, or the path breaks when they move.</source>
        <translation>Скан %1 лежит вне папки полевого журнала: храните их вместе, иначе путь нарушится при переносе.</translation>
    </message>
    <message>
        <location filename="../../app/gui/plates.py" line="235"/>
        <source>u %1, v %2 px (this field book keeps no pixel coordinates)</source>
        <translation>u %1, v %2 пикс. (в этом журнале нет пиксельных координат)</translation>
    </message>
    <message>
        <location filename="../../app/gui/plates.py" line="240"/>
        <source>Select the row of the point in the table first.</source>
        <translation>Сначала выберите строку точки в таблице.</translation>
    </message>
</context>
<context>
    <name>PlotsView</name>
    <message>
        <location filename="../../app/gui/plots_view.py" line="122"/>
        <source>Residual vectors</source>
        <translation>Векторы поправок</translation>
    </message>
    <message>
        <location filename="../../app/gui/plots_view.py" line="122"/>
        <source>v per point</source>
        <translation>Поправки v по точкам</translation>
    </message>
    <message>
        <location filename="../../app/gui/plots_view.py" line="123"/>
        <source>Angles α, ω, κ</source>
        <translation>Углы α, ω, κ</translation>
    </message>
    <message>
        <location filename="../../app/gui/plots_view.py" line="123"/>
        <source>Parallax</source>
        <translation>Параллаксы</translation>
    </message>
</context>
<context>
    <name>PreviewModel</name>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="84"/>
        <source>Point</source>
        <translation>Точка</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="84"/>
        <source>Faces</source>
        <translation>Круги</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="84"/>
        <source>Spread Hz (″)</source>
        <translation>Расхождение Hz (″)</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="85"/>
        <source>Spread V (″)</source>
        <translation>Расхождение V (″)</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="85"/>
        <source>In the book</source>
        <translation>В журнале</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="118"/>
        <source>Seen in one face only: the collimation and index errors are not cancelled</source>
        <translation>Наблюдена при одном круге: коллимационная ошибка и место нуля не исключены</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="120"/>
        <source>Face I − face II: Hz %1″, V index %2″</source>
        <translation>КЛ − КП: Hz %1″, место нуля V %2″</translation>
    </message>
</context>
<context>
    <name>ProjectPanel</name>
    <message>
        <location filename="../../app/gui/project_panel.py" line="128"/>
        <source>Project</source>
        <translation>Проект</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="128"/>
        <source>Operator</source>
        <translation>Исполнитель</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="129"/>
        <source>Date</source>
        <translation>Дата</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="129"/>
        <source>Camera</source>
        <translation>Камера</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="130"/>
        <source>Focal length, left</source>
        <translation>Фокусное расстояние, левый</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="130"/>
        <source>Focal length, right</source>
        <translation>Фокусное расстояние, правый</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="131"/>
        <source>Plate format</source>
        <translation>Формат пластинки</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="131"/>
        <source>Angle unit</source>
        <translation>Единица углов</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="132"/>
        <source>Vertical angles</source>
        <translation>Вертикальные углы</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="132"/>
        <source>Frame</source>
        <translation>Система отсчёта</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="133"/>
        <source>Base azimuth</source>
        <translation>Дирекционный угол базиса</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="133"/>
        <source>Model</source>
        <translation>Модель</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="134"/>
        <source>σ of x, z</source>
        <translation>σ координат x, z</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="135"/>
        <source>σ of directions</source>
        <translation>σ направлений</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="136"/>
        <source>Weighting</source>
        <translation>Веса</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="138"/>
        <source> mm</source>
        <translation> мм</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="139"/>
        <source> µm</source>
        <translation> мкм</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="143"/>
        <source>How angles are shown. A bare number is always decimal degrees (gon with gon); type DMS with its marks or spaces: 330°51&apos;29.5&quot; or 330 51 29.5</source>
        <translation>Как показывать углы. Число без знаков — всегда десятичные градусы (при гонах — гоны); градусы, минуты и секунды пишите со знаками или через пробел: 330°51&apos;29.5&quot; или 330 51 29.5</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="146"/>
        <source>DMS</source>
        <translation>° ′ ″</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="146"/>
        <source>degrees</source>
        <translation>градусы</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="147"/>
        <source>gon</source>
        <translation>гоны</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="148"/>
        <source>elevation β</source>
        <translation>угол наклона β</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="149"/>
        <source>zenith distance Z</source>
        <translation>зенитное расстояние Z</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="150"/>
        <source>azimuth</source>
        <translation>дирекционные углы</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="150"/>
        <source>base</source>
        <translation>от базиса</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="151"/>
        <source>general (α, ω, κ)</source>
        <translation>общий случай (α, ω, κ)</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="152"/>
        <source>convergent (α)</source>
        <translation>конвергентный (α)</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="153"/>
        <source>uniformly deviated (one α)</source>
        <translation>равномерно отклонённый (один α)</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="163"/>
        <source>propagate direction σ</source>
        <translation>учитывать σ направлений</translation>
    </message>
    <message>
        <location filename="../../app/gui/project_panel.py" line="261"/>
        <source>%1 is not a plate format: write its size in cm, like 18x24</source>
        <translation>%1 — не формат пластинки: укажите размер в см, например 18x24</translation>
    </message>
</context>
<context>
    <name>QFileDialog</name>
    <message>
        <location filename="../../app/gui/qt_texts.py" line="14"/>
        <source>&amp;Look in:</source>
        <translation>&amp;Перейти к:</translation>
    </message>
    <message>
        <location filename="../../app/gui/qt_texts.py" line="15"/>
        <source>Files of &amp;type:</source>
        <translation>&amp;Типы файлов:</translation>
    </message>
</context>
<context>
    <name>ResultsTable</name>
    <message>
        <location filename="../../app/gui/results_view.py" line="156"/>
        <source>Copy</source>
        <translation>Копировать</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="163"/>
        <source>Use</source>
        <translation>Использовать</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="164"/>
        <source>Do not use</source>
        <translation>Не использовать</translation>
    </message>
</context>
<context>
    <name>ResultsView</name>
    <message>
        <location filename="../../app/gui/results_view.py" line="247"/>
        <source>µm</source>
        <translation>мкм</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="248"/>
        <source>Image</source>
        <translation>Снимок</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="248"/>
        <location filename="../../app/gui/results_view.py" line="251"/>
        <source>Point</source>
        <translation>Точка</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="249"/>
        <location filename="../../app/gui/results_view.py" line="251"/>
        <source>Used</source>
        <translation>Исп.</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="249"/>
        <source>Outlier</source>
        <translation>Грубая ошибка</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="296"/>
        <source>Rows skipped (invalid cells): %1</source>
        <translation>Пропущены строки (ошибочные ячейки): %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="302"/>
        <source>Left image</source>
        <translation>Левый снимок</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="302"/>
        <source>Right image</source>
        <translation>Правый снимок</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="304"/>
        <source>no points</source>
        <translation>нет точек</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="313"/>
        <source>fixed</source>
        <translation>фиксирован</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="319"/>
        <source>no redundancy</source>
        <translation>нет избыточных измерений</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="321"/>
        <source>accepted</source>
        <translation>принята</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="321"/>
        <source>σ0 too small</source>
        <translation>σ0 слишком мала</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="322"/>
        <source>σ0 too large</source>
        <translation>σ0 слишком велика</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="327"/>
        <source>dof</source>
        <translation>число избыточных</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="327"/>
        <source>global χ² test</source>
        <translation>глобальный тест χ²</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="327"/>
        <source>Outliers</source>
        <translation>Грубые ошибки</translation>
    </message>
    <message>
        <location filename="../../app/gui/results_view.py" line="328"/>
        <source>α from the base normal</source>
        <translation>α от нормали к базису</translation>
    </message>
</context>
<context>
    <name>Stages</name>
    <message>
        <location filename="../../app/gui/stages.py" line="19"/>
        <source>Book</source>
        <translation>Журнал</translation>
    </message>
    <message>
        <location filename="../../app/gui/stages.py" line="20"/>
        <source>Plates</source>
        <translation>Снимки</translation>
    </message>
    <message>
        <location filename="../../app/gui/stages.py" line="21"/>
        <source>Orientation</source>
        <translation>Ориентирование</translation>
    </message>
    <message>
        <location filename="../../app/gui/stages.py" line="22"/>
        <source>Object points</source>
        <translation>Точки объекта</translation>
    </message>
    <message>
        <location filename="../../app/gui/stages.py" line="23"/>
        <source>Report</source>
        <translation>Отчёт</translation>
    </message>
    <message>
        <location filename="../../app/gui/stages.py" line="24"/>
        <source>Surface</source>
        <translation>Поверхность</translation>
    </message>
    <message>
        <location filename="../../app/gui/stages.py" line="148"/>
        <source>Project and stations</source>
        <translation>Проект и станции</translation>
    </message>
    <message>
        <location filename="../../app/gui/stages.py" line="149"/>
        <source>Show or hide the project&apos;s and the stations&apos; fields beside the tables</source>
        <translation>Показать или скрыть поля проекта и станций рядом с таблицами</translation>
    </message>
    <message>
        <location filename="../../app/gui/report_stage.py" line="73"/>
        <source>Export report…</source>
        <translation>Экспорт отчёта…</translation>
    </message>
    <message>
        <location filename="../../app/gui/report_stage.py" line="74"/>
        <source>PDF, HTML or an Excel workbook</source>
        <translation>PDF, HTML или книга Excel</translation>
    </message>
    <message>
        <location filename="../../app/gui/report_stage.py" line="93"/>
        <source>Making the preview…</source>
        <translation>Готовится просмотр…</translation>
    </message>
    <message>
        <location filename="../../app/gui/report_stage.py" line="129"/>
        <source>The report of the book as it is now</source>
        <translation>Отчёт по журналу в его нынешнем виде</translation>
    </message>
    <message>
        <location filename="../../app/gui/surface_stage.py" line="113"/>
        <source>Cell</source>
        <translation>Ячейка</translation>
    </message>
    <message>
        <location filename="../../app/gui/surface_stage.py" line="114"/>
        <source>Contour interval</source>
        <translation>Высота сечения</translation>
    </message>
    <message>
        <location filename="../../app/gui/surface_stage.py" line="115"/>
        <source>Compute surface</source>
        <translation>Построить поверхность</translation>
    </message>
    <message>
        <location filename="../../app/gui/surface_stage.py" line="116"/>
        <source>Cancel</source>
        <translation>Отмена</translation>
    </message>
    <message>
        <location filename="../../app/gui/surface_stage.py" line="118"/>
        <source>Both plates scanned and oriented and both stations known: match them densely into a DEM</source>
        <translation>Оба снимка отсканированы и ориентированы, обе станции известны: сопоставить их плотно и построить ЦМР</translation>
    </message>
    <message>
        <location filename="../../app/gui/surface_stage.py" line="140"/>
        <source>Matching the pair…</source>
        <translation>Сопоставление стереопары…</translation>
    </message>
</context>
<context>
    <name>StationsPanel</name>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="45"/>
        <source>Stations (object points)</source>
        <translation>Станции (точки объекта)</translation>
    </message>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="46"/>
        <source>Station L: E N H, m</source>
        <translation>Станция L: E N H, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="47"/>
        <source>Station R: E N H, m</source>
        <translation>Станция R: E N H, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="48"/>
        <source>or base length, m</source>
        <translation>или длина базиса, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="49"/>
        <source>base height difference, m</source>
        <translation>превышение по базису, м</translation>
    </message>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="50"/>
        <source>Refraction coefficient k</source>
        <translation>Коэффициент рефракции k</translation>
    </message>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="53"/>
        <source>0.13</source>
        <translation>0,13</translation>
    </message>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="54"/>
        <source>Earth curvature</source>
        <translation>Кривизна Земли</translation>
    </message>
    <message>
        <location filename="../../app/gui/stations_panel.py" line="56"/>
        <source>With a base length (and the base azimuth of the project) station L stands at 0, 0, 0 and station R follows from them</source>
        <translation>С длиной базиса (и дирекционным углом базиса проекта) станция L стоит в точке 0, 0, 0, а станция R вычисляется по ним</translation>
    </message>
</context>
<context>
    <name>commands</name>
    <message>
        <location filename="../../app/gui/commands.py" line="18"/>
        <source>point</source>
        <translation>точка</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="18"/>
        <source>Use</source>
        <translation>Исп.</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="25"/>
        <source>the left table</source>
        <translation>левой таблицы</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="26"/>
        <source>the right table</source>
        <translation>правой таблицы</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="31"/>
        <source>model</source>
        <translation>модель</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="32"/>
        <source>frame</source>
        <translation>система отсчёта</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="33"/>
        <source>base azimuth</source>
        <translation>дирекционный угол базиса</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="34"/>
        <source>angle unit</source>
        <translation>единица углов</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="35"/>
        <source>vertical angles</source>
        <translation>вертикальные углы</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="36"/>
        <source>σ of x, z</source>
        <translation>σ координат x, z</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="37"/>
        <source>σ of directions</source>
        <translation>σ направлений</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="38"/>
        <source>weighting</source>
        <translation>веса</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="39"/>
        <source>plate format</source>
        <translation>формат пластинки</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="40"/>
        <source>focal length, left</source>
        <translation>фокусное расстояние, левый</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="41"/>
        <source>focal length, right</source>
        <translation>фокусное расстояние, правый</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="42"/>
        <source>project name</source>
        <translation>название проекта</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="43"/>
        <source>operator</source>
        <translation>исполнитель</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="44"/>
        <source>date</source>
        <translation>дата</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="45"/>
        <source>camera</source>
        <translation>камера</translation>
    </message>
    <message>
        <location filename="../../app/gui/commands.py" line="63"/>
        <source>%1 in row %2 of %3</source>
        <translation>%1 в строке %2 %3</translation>
    </message>
</context>
<context>
    <name>errors</name>
    <message>
        <location filename="../../app/gui/errors.py" line="44"/>
        <source>PhotoTheo</source>
        <extracomment>False in a run nobody watches (``--screenshot``): a box would wait for a click forever, so what it would say goes to stderr as one line instead</extracomment>
        <translation>PhotoTheo</translation>
    </message>
    <message>
        <location filename="../../app/gui/errors.py" line="61"/>
        <source>Unexpected error</source>
        <translation>Непредвиденная ошибка</translation>
    </message>
    <message>
        <location filename="../../app/gui/errors.py" line="62"/>
        <source>Something went wrong inside PhotoTheo. Your data is kept; you can go on working and save. Please report the details below.</source>
        <translation>Внутренняя ошибка PhotoTheo. Ваши данные сохранены в окне; можно продолжать работу и сохранить их. Пожалуйста, сообщите подробности, приведённые ниже.</translation>
    </message>
</context>
<context>
    <name>gsi_import</name>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="328"/>
        <source>Typed values differ</source>
        <translation>Введённые значения отличаются</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="332"/>
        <source>%1 typed value(s) differ from the file:</source>
        <translation>Введённых значений, отличающихся от файла: %1</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="335"/>
        <source>Overwrite</source>
        <translation>Заменить</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="337"/>
        <source>Keep typed</source>
        <translation>Оставить введённые</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="355"/>
        <source>The book already holds these directions.</source>
        <translation>Эти направления уже есть в журнале.</translation>
    </message>
    <message>
        <location filename="../../app/gui/gsi_import.py" line="357"/>
        <source>import directions</source>
        <translation>импорт направлений</translation>
    </message>
</context>
</TS>
