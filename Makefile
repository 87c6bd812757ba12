# The README's two commands:
#   make demo   build, then show what glint does
#   make test   build with -Werror and run every test; then the same under
#               AddressSanitizer + UBSan; then the portable-only build; then
#               the formula parser's fuzz target for a minute
# Both install missing system packages first (scripts/deps.sh).
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD ?= build
SAN_BUILD ?= build-sanitize
PORTABLE_BUILD ?= build-portable
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
CMAKE_FLAGS ?=

.PHONY: all deps build demo bench test test-release test-sanitize test-portable test-fuzz fuzz install clean

all: build

deps:
	@scripts/deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)/glint

# Speed against the peers (about a minute; 'glint bench --quick' for seconds).
bench: build
	$(BUILD)/glint bench
	$(BUILD)/bench_render_frame

test: deps
	$(MAKE) test-release test-sanitize test-portable test-fuzz

test-release:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# Everything again with the sanitizers (exhaustive sweeps sampled: every
# 127th float).
test-sanitize:
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLINT_WERROR=ON -DGLINT_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(SAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS)

# The build without the x86 kernels (GLINT_SIMD=OFF): the lobe tests.
test-portable:
	cmake -S . -B $(PORTABLE_BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON -DGLINT_SIMD=OFF -DGLINT_TEST_STRIDE=251 $(CMAKE_FLAGS)
	cmake --build $(PORTABLE_BUILD) -j $(JOBS)
	ctest --test-dir $(PORTABLE_BUILD) --output-on-failure -j $(JOBS) -L lobe

# The formula parser's fuzz target (clang, libFuzzer, ASan + UBSan) for
# FUZZ_SECONDS on the committed seeds (new finds go into the build's own
# corpus); a crash, leak or sanitizer report fails.
test-fuzz:
	CC=clang cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLINT_FUZZ=ON -DGLINT_TESTS=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_formula
	mkdir -p $(FUZZ_BUILD)/corpus
	ASAN_OPTIONS=detect_leaks=1 $(FUZZ_BUILD)/fuzz_formula -max_total_time=$(FUZZ_SECONDS) \
	  -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 $(FUZZ_BUILD)/corpus tests/fuzz/corpus

# The same for as long as you like: make fuzz FUZZ_SECONDS=3600
fuzz: deps test-fuzz

install: build
	cmake --install $(BUILD)

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(PORTABLE_BUILD) $(FUZZ_BUILD)
