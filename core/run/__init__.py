"""What runs a book end to end and reads or writes its files: the pipeline, the readers
of CSV, XLSX and project files, the serialisation of results, matching and the combined book."""
