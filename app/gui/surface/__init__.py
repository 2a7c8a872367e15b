"""The Surface stage: the DEM, contours and cloud computed on a worker and shown."""
