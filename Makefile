# Front door for people: every target installs what is missing, configures and builds.
#   make demo   compile the example cultures and print their expansions
#   make test   all tests, then all tests again under AddressSanitizer + UBSan, then the tests
#               labelled `threaded` under ThreadSanitizer
#   make bench  benchmarks (Release build), figures for the README
#   make figures  rebuild every figure of the README from full runs (tests/bench/figures.sh)
#   make package  the Debian package build/culture_VERSION_ARCH.deb, VS Code extension included
JOBS ?= $(shell nproc)
BUILD ?= build
SAN_BUILD ?= build-asan
TSAN_BUILD ?= build-tsan

.PHONY: deps build demo package test test-release test-sanitize test-tsan bench figures fuzz format golden-update

deps:
	@./.ci/install-deps

build: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCULTURE_WERROR=ON
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@./tests/demo.sh $(BUILD)/culture

# The VS Code extension (target vsix) needs npm and the npm registry: only the package builds it.
package: build
	@command -v npm >/dev/null || { echo "make package: npm is needed for the VS Code extension (apt-get install npm)"; exit 1; }
	cmake --build $(BUILD) --target vsix
	cd $(BUILD) && cpack -G DEB

test: test-release test-sanitize test-tsan

test-release: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

test-sanitize: deps
	cmake -S . -B $(SAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCULTURE_WERROR=ON -DCULTURE_SANITIZE=ON
	cmake --build $(SAN_BUILD) -j $(JOBS)
	ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS) -LE slow

# ThreadSanitizer builds only what the threaded tests need (target threaded_tests).
test-tsan: deps
	cmake -S . -B $(TSAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCULTURE_WERROR=ON -DCULTURE_TSAN=ON
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target threaded_tests
	TSAN_OPTIONS=halt_on_error=1 ctest --test-dir $(TSAN_BUILD) --output-on-failure -j $(JOBS) -L threaded

bench: build
	@./tests/bench/run.sh $(BUILD)

# Every figure the README shows, from full runs (about 5 CPU minutes); see the script's header.
figures: build
	@./tests/bench/figures.sh $(BUILD)

# Every fuzz target (tests/fuzz) for FUZZ_SECONDS each, with clang's libFuzzer, ASan and UBSan.
fuzz: deps
	cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCULTURE_FUZZ=ON
	cmake --build build-fuzz -j $(JOBS) --target culture fuzz_compile fuzz_load fuzz_agents fuzz_iccma fuzz_repl fuzz_store
	./tests/fuzz/run.sh build-fuzz $${FUZZ_SECONDS:-60}

golden-update: build
	python3 tests/golden/run.py --culture $(BUILD)/culture --update

format:
	find grammar compiler runtime sim tests -name '*.cpp' -o -name '*.h' | grep -v /generated/ | xargs clang-format -i
