# The front door: thin wrappers over `cmake --preset`. Every target installs missing Debian
# packages first (scripts/debian-packages.txt), so a fresh Debian 12 machine needs nothing else.
.PHONY: all deps build demo test bench debug asan test-asan fuzz install format clean

OUT ?= out
# ccache hits across clones in other folders (CI clones afresh): hash paths relative to here.
export CCACHE_BASEDIR ?= $(CURDIR)
PREFIX ?= $(CURDIR)/build/install
FUZZ_SECONDS ?= 60

all: build

deps:
	@scripts/install-deps.sh

build: deps
	cmake --preset release
	cmake --build --preset release

# The paper's three studies with both backends: report and figures in $(OUT)/paper/.
demo: build
	scripts/demo.sh build/release/bin/pemo $(OUT)

test: build
	ctest --preset release

bench: deps
	cmake --preset release
	cmake --build --preset release --target benchmarks
	scripts/run-benchmarks.sh build/release

debug: deps
	cmake --preset debug
	cmake --build --preset debug

asan: deps
	cmake --preset asan
	cmake --build --preset asan

# The asan test preset sets ASAN_OPTIONS/UBSAN_OPTIONS (docs/robustness.md, "Sanitizers in CI", says why).
test-asan: asan
	ctest --preset asan

# libFuzzer targets of tests/fuzz, FUZZ_SECONDS each (clang; findings in build/fuzz/fuzz-work/).
fuzz: deps
	cmake --preset fuzz
	cmake --build --preset fuzz
	scripts/run-fuzz.sh build/fuzz $(FUZZ_SECONDS)

install: build
	cmake --install build/release --prefix $(PREFIX)

format:
	git ls-files '*.cpp' '*.hpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build
