"""The field book: typed cells and their grammar, the stations' rows, the plates' setup
and measured rows, the observations made of them, and the instrument's GSI files."""
