# Command-line tests: the executable's own error messages and help output.
