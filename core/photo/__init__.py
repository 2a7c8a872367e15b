"""The kernels of photogrammetry and image measurement: direction cosines and the
Jacobian, the adjustment's iteration and its statistics, interior orientation, prediction,
intersection, template matching and fiducial marks. They take arrays, never a field book."""
