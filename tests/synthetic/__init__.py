"""Seeded synthetic truth for the tests, the benchmarks and the samples (never shipped): field
books from known orientations, surveys with stations, scanned plates with their marks, pairs of
rendered scenes, and GSI files written from a book."""
