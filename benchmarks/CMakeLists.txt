# Benchmarks: run time against error, scaling, stress. Built, not run by ctest.
