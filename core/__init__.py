"""PhotoTheo core: the pure solver and field-book package.

Nothing here imports Qt, matplotlib or ``app`` (``tests/project/test_core_pure.py`` proves it),
so the solver can run in scripts, in a worker thread and in the command line alike.

Modules
-------
angles     parse and format angles (degrees, DMS, gon, zenith distance)
geometry   direction cosines (1), theoretical coordinates, the exact Jacobian (3)
solver     least-squares orientation of one image / a pair, result objects
stats      redundancy numbers, standardized residuals, the global chi-square test
fieldbook  the field book: raw typed cells, validation, numeric observations
io         CSV / XLSX / project-file readers and writers
interior   interior orientation of a scanned plate: pixels ↔ plate millimetres (§9)
plate      a station's plate setup (scan, model, pitch, fiducial marks) and its header keys
plate_rows rows measured on the scan (u, v) or not yet measured, around the x, z parser
predict    predicted positions x°, z°, u°, v° of every point with λ, β, with their 1σ
"""

__all__ = ["__version__"]
__version__ = "0.1.0"
