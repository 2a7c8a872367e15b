"""The Plates stage: each station's scan in a tiled view with its overlays, the loader, the
fiducial marks found or clicked, the points matched on the other plate."""
