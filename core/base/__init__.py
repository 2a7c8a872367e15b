"""What every layer shares: the number and angle grammars, the vocabulary, the limits,
the message catalogue, the problems and errors, atomic writing and JSON output."""
