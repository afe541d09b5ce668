# Tutorials: numbered, self-contained cases; each runs in CTest in a short mode.
