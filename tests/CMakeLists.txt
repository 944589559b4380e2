# Unit tests (doctest), golden tests, conformance tests, fuzz targets and benchmarks.
