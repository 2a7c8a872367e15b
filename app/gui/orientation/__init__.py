"""The Orientation stage: the results' tables of each image and of the parallaxes."""
