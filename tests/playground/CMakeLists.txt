# The playground's tests (tests/playground): added with the test scripts.
