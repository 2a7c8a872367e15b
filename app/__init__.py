"""PhotoTheo application: the Qt window, plots, reports and the command line."""
