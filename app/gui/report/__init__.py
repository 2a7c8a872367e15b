"""The Report stage: the preview painted on a worker, and the export of the report."""
