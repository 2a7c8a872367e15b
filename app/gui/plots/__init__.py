"""The plots of the Orientation and Object points stages: figures drawn on a worker into images,
picked, zoomed and saved."""
