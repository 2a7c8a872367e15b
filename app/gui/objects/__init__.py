"""The Object points stage: the catalogue of intersected points and the plan view."""
