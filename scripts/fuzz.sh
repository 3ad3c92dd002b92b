#!/usr/bin/env bash
# Fuzzes the compiler front end (preprocessor + parser + checker) with libFuzzer; docs/fuzzing.md.
#
#   scripts/fuzz.sh [SECONDS] [extra libFuzzer options...]     (default: 600 seconds)
#
# Configures and builds build-fuzz (clang, FACET_FUZZ=ON: ASan+UBSan+libFuzzer, compiler libraries only),
# copies the repository's .slang files into build-fuzz/fuzz-seeds, and runs one fuzzing process at low
# priority (one process: no -jobs/-fork) with the dictionary tests/fuzz/slang.dict. New interesting inputs collect in build-fuzz/fuzz-corpus
# (kept between runs); crashes, hangs (-timeout=10) and out-of-memory inputs land in build-fuzz/fuzz-artifacts.
# Environment: FACET_FUZZ_BUILD_DIR (default build-fuzz), FACET_FUZZ_JOBS (ninja -j, default 2).
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FACET_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${1:-600}"
shift || true

if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DFACET_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
nice ninja -C "$build" -j"${FACET_FUZZ_JOBS:-2}" facet_frontend_fuzzer facet_fuzz_regressions

seeds="$build/fuzz-seeds"
corpus="$build/fuzz-corpus"
artifacts="$build/fuzz-artifacts"
mkdir -p "$seeds" "$corpus" "$artifacts"
# The seed corpus: every .slang file of the tests and the fuzz regressions (copied, not kept in git twice).
n=0
while IFS= read -r -d '' file; do
  cp "$file" "$seeds/$(echo "${file#"$root"/}" | tr '/' '_')"
  n=$((n + 1))
done < <(find "$root/tests/diagnostics" "$root/tests/compiler" "$root/tests/fuzz/regressions" -name '*.slang' -print0)
echo "fuzz.sh: $n seed files in $seeds; running for $seconds s"

# The first corpus folder receives new inputs; the seeds are read only.
exec nice -n 10 "$build/tests/fuzz/facet_frontend_fuzzer" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -dict="$root/tests/fuzz/slang.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
  "$@" "$corpus" "$seeds"
