# Front door for people: every target installs what is missing, configures and builds.
#   make demo   compile the example cultures and print their expansions
#   make test   all tests, then all tests again under AddressSanitizer + UBSan, then the tests
#               labelled `threaded` under ThreadSanitizer, then the playground (WebAssembly)
#               and its tests when Emscripten is installed
#   make playground  the playground page build-wasm/playground.html (needs Emscripten and npm)
#   make bench  benchmarks (Release build), figures for the README
#   make figures  rebuild every figure of the README from full runs (tests/bench/figures.sh)
#   make package  the Debian package build/culture_VERSION_ARCH.deb, VS Code extension included
JOBS ?= $(shell nproc)
BUILD ?= build
SAN_BUILD ?= build-asan
TSAN_BUILD ?= build-tsan
WASM_BUILD ?= build-wasm
# Debian's Emscripten runs its JavaScript parts on the system Node with Debian's node modules.
EMENV = NODE_PATH=/usr/share/nodejs

.PHONY: deps build demo package test test-release test-sanitize test-tsan test-wasm playground bench figures fuzz format golden-update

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

test: test-release test-sanitize test-tsan test-wasm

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

# The playground (README "Playground"): the WebAssembly module and the page, then their tests
# against the native build's answers. Skipped with a notice where Emscripten is not installed.
playground: build
	@command -v emcmake >/dev/null || { echo "make playground: Emscripten is needed (apt-get install emscripten)"; exit 1; }
	$(EMENV) emcmake cmake -S . -B $(WASM_BUILD) -G Ninja -DCULTURE_WASM=ON -DCMAKE_BUILD_TYPE=Release \
	  -DCULTURE_WERROR=ON -DCULTURE_NATIVE=$(abspath $(BUILD))/culture
	$(EMENV) cmake --build $(WASM_BUILD) -j $(JOBS)
	@echo "open $(abspath $(WASM_BUILD))/playground.html"

test-wasm: build
	@if command -v emcmake >/dev/null; then $(MAKE) --no-print-directory playground && \
	  ctest --test-dir $(WASM_BUILD) --output-on-failure; \
	else echo "test-wasm: Emscripten is not installed (apt-get install emscripten): skipped"; fi

bench: build
	@./tests/bench/run.sh $(BUILD)

# Every figure the README shows, from full runs (about 5 CPU minutes); see the script's header.
figures: build
	@./tests/bench/figures.sh $(BUILD)

# Every fuzz target (tests/fuzz) for FUZZ_SECONDS each, with clang's libFuzzer, ASan and UBSan.
fuzz: deps
	cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCULTURE_FUZZ=ON
	cmake --build build-fuzz -j $(JOBS) --target culture fuzz_compile fuzz_load fuzz_agents fuzz_iccma fuzz_repl fuzz_store fuzz_scenario
	./tests/fuzz/run.sh build-fuzz $${FUZZ_SECONDS:-60}

golden-update: build
	python3 tests/golden/run.py --culture $(BUILD)/culture --update

format:
	find grammar compiler runtime sim tests -name '*.cpp' -o -name '*.h' | grep -v /generated/ | xargs clang-format -i
