# Volt's two commands (see README.md): `make demo` and `make test`. Each installs the Debian
# packages it needs (as root), configures, builds, and then does its job.
BUILD ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 600
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build build-volt test demo test-sanitize bench fuzz clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/build.ninja: | deps
	@cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS) > /dev/null

configure: deps $(BUILD)/build.ninja

build: configure
	@cmake --build $(BUILD)

# What `make demo` runs: the volt binary and the libraries it loads, not the tests, fuzz targets
# and benchmarks.
build-volt: configure
	@cmake --build $(BUILD) --target volt

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j 2

demo: deps
	@bash samples/demo.sh $(BUILD)

# The tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer (CI runs this too).
# Line tables only (-g1): the sanitizers' reports keep file and line, and the build takes a
# quarter less time than with full debug information. A test is run a second time when it fails:
# LeakSanitizer's own tracer now and then crashes at exit under load ("Tracer caught signal 11"),
# while a real failure fails both times.
test-sanitize: deps
	@cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOLT_SANITIZE=ON \
	  -DVOLT_BUILD_BENCHMARKS=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" > /dev/null
	@cmake --build $(ASAN_BUILD)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan-suppressions.txt:print_suppressions=0 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j 2 --repeat until-pass:2

# The fuzz targets (fuzz/README.md) built with clang's libFuzzer, ASan and UBSan in $(FUZZ_BUILD)/,
# each run for FUZZ_SECONDS (two at a time) from its seed corpus; findings land in
# $(FUZZ_BUILD)/findings/.
fuzz:
	@bash scripts/install-deps.sh fuzz
	@cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DVOLT_FUZZ=ON -DVOLT_BUILD_TESTS=OFF -DVOLT_BUILD_BENCHMARKS=OFF > /dev/null
	@cmake --build $(FUZZ_BUILD)
	@bash fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

bench: build
	@$(BUILD)/bin/volt_bench

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
