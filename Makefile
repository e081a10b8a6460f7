# The two user commands: `make demo` and `make test`. Both install missing
# dependencies (scripts/install-deps, apt-get), configure and build with CMake, then run.
BUILD_DIR ?= build
ASAN_DIR ?= build-asan
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test test-asan bench install clean python-cdecl rust-bindgen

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
	rm -rf $(BUILD_DIR) $(ASAN_DIR)
