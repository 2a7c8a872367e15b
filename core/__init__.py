"""PhotoTheo core: the pure solver and field-book package.

Nothing here imports Qt, matplotlib or ``app`` (``tests/project/test_core_pure.py`` proves it),
so the solver can run in scripts, in a worker thread and in the command line alike.

Packages, one per layer, each importing only those below it (``make lint`` checks it)
--------------------------------------------------------------------------------------
base     what every layer shares: angles, numbers, vocabulary, limits, messages, errors
photo    the kernels: geometry, the adjustment, statistics, interior orientation, prediction,
         intersection, template matching, fiducial marks
book     the field book: typed cells, stations, plates, observations, GSI files
solve    the orientation of the images, object points, the combined adjustment, epipolar lines
run      a book run end to end (``run.pipeline``) and its files read and written
surface  the DEM, point cloud and contours of an oriented pair
"""

__all__ = ["__version__"]
__version__ = "0.1.0"
