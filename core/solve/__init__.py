"""The solving of a book's observations: the orientation of each image, the object
points, the combined adjustment and the epipolar geometry of an oriented pair."""
