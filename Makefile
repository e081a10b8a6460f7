# The two user commands: `make demo` and `make test`. Both install missing
# dependencies (scripts/install-deps, apt-get), configure and build with CMake, then run.
BUILD_DIR ?= build
ASAN_DIR ?= build-asan
FUZZ_DIR ?= build-fuzz
TSAN_DIR ?= build-tsan
FUZZ_SECONDS ?= 60
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test test-asan fuzz-build fuzz tsan-build test-tsan bench install clean python-cdecl rust-bindgen

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	scripts/demo $(BUILD_DIR)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# The unit and C API tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
# (Python tests would need libasan preloaded into the interpreter, and the consumer
# tests re-install the tree; both run in `make test`.)
test-asan: deps
	cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEMOPLAN_SANITIZE=ON \
	  -DDEMOPLAN_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(ASAN_DIR) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp OPENCV_VIDEOIO_PRIORITY_GSTREAMER=0 \
	  ctest --test-dir $(ASAN_DIR) --output-on-failure -j $(JOBS) -E '^(python|consumer)'

# libFuzzer targets of every parser and buffer entry point (tests/fuzz), built with clang
# under ASan+UBSan, each run for FUZZ_SECONDS (scripts/fuzz; findings in $(FUZZ_DIR)).
# Only the library and the fuzzers are built.
fuzz-build:
	scripts/install-deps --clang
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -gline-tables-only -DNDEBUG" \
	  "-DCMAKE_C_FLAGS_RELEASE=-O1 -gline-tables-only -DNDEBUG" -DDEMOPLAN_FUZZ=ON \
	  -DDEMOPLAN_BUILD_TESTS=OFF -DDEMOPLAN_BUILD_BENCH=OFF -DDEMOPLAN_BUILD_TOOLS=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzzers

fuzz: fuzz-build
	scripts/fuzz $(FUZZ_DIR) $(FUZZ_SECONDS)

# The thread tests (capi_threads, capi_determinism) under ThreadSanitizer (clang); only
# they, the library and its loader helpers are built.
tsan-build:
	scripts/install-deps --clang
	cmake -S . -B $(TSAN_DIR) -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g -DNDEBUG" \
	  "-DCMAKE_C_FLAGS_RELEASE=-O1 -g -DNDEBUG" -DDEMOPLAN_TSAN=ON \
	  -DDEMOPLAN_BUILD_BENCH=OFF -DDEMOPLAN_BUILD_TOOLS=OFF $(CMAKE_FLAGS)
	cmake --build $(TSAN_DIR) -j $(JOBS) --target capi_threads capi_determinism

test-tsan: tsan-build
	TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$(CURDIR)/tests/sanitizers/tsan.supp" \
	  ctest --test-dir $(TSAN_DIR) --output-on-failure -R '^capi_(threads|determinism)$$'

bench: build
	scripts/bench $(BUILD_DIR)

# Regenerates the Python binding's declarations from include/demoplan.h (after a header
# change; python.test_cdecl fails until this is run and the file committed).
python-cdecl: deps
	/usr/bin/python3 bindings/python/gen_cdecl.py

# Regenerates the Rust binding's raw declarations from include/demoplan.h with Debian's
# bindgen (after a header change; rust.bindings fails until this is run and the file
# committed).
rust-bindgen: deps
	bindings/rust/gen-bindings.sh

install: build
	cmake --install $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR) $(FUZZ_DIR) $(TSAN_DIR)
