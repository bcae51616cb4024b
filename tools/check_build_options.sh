#!/usr/bin/env bash
# Configures twolink with every combination of TWOLINK_BUILD_APP, TWOLINK_BUILD_TESTS and
# TWOLINK_BUILD_BENCHMARKS (8 combinations, Release, each in its own folder under /tmp),
# builds some of them, and fails if any configure or build fails or a build lacks the
# programs its options promise (twolink, tests/test_arm, bench/twolink_bench) or has
# ones they exclude. Also configures the library with TWOLINK_WITH_IPOPT=OFF and checks
# that Ipopt is then absent from it.
#
#   tools/check_build_options.sh [--build LIST] [--jobs N] [--keep] [-- CMAKE_ARGS...]
#
# --build LIST  comma-separated combinations to build after configuring all 8:
#               none, app, tests, bench, app-tests, app-bench, tests-bench, all;
#               "" builds nothing. Default: none,bench,tests,app (each differs in which
#               targets exist and what twolink_io is needed for).
# --jobs N      parallel build jobs (default 2)
# --keep        keep the build folders (printed at the end)
# CMAKE_ARGS    passed to every configure, e.g. -DTWOLINK_WERROR=ON
set -euo pipefail
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)

build_list="none,bench,tests,app"
jobs=2
keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build_list=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    --) shift; break ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "check_build_options.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
extra=("$@")

name_of() {  # app tests bench (each ON or OFF) -> combination name
  local parts=()
  [ "$1" = ON ] && parts+=(app)
  [ "$2" = ON ] && parts+=(tests)
  [ "$3" = ON ] && parts+=(bench)
  case ${#parts[@]} in
    0) echo none ;;
    3) echo all ;;
    *) (IFS=-; echo "${parts[*]}") ;;
  esac
}

combos=()
for app in OFF ON; do
  for tests in OFF ON; do
    for bench in OFF ON; do combos+=("$app $tests $bench"); done
  done
done
# Reject a misspelt --build name before spending minutes on the others.
known=" "
for c in "${combos[@]}"; do known+="$(name_of $c) "; done
IFS=, read -r -a wanted <<< "$build_list"
for w in "${wanted[@]}"; do
  [[ "$known" == *" $w "* ]] || { echo "check_build_options.sh: no combination '$w' (one of:$known)" >&2; exit 2; }
done

top=$(mktemp -d /tmp/twolink-options.XXXXXX)
[ "$keep" -eq 1 ] || trap 'rm -rf "$top"' EXIT
failures=()
report=()

# A program that must be there, or must not: path relative to the build folder.
expect() {  # dir want(ON/OFF) relpath
  if [ "$2" = ON ] && [ ! -x "$1/$3" ]; then echo "missing $3"; fi
  if [ "$2" = OFF ] && [ -e "$1/$3" ]; then echo "unexpected $3"; fi
}

for c in "${combos[@]}"; do
  read -r app tests bench <<< "$c"
  name=$(name_of "$app" "$tests" "$bench")
  dir=$top/$name
  flags=(-DCMAKE_BUILD_TYPE=Release -DTWOLINK_BUILD_APP="$app" -DTWOLINK_BUILD_TESTS="$tests"
         -DTWOLINK_BUILD_BENCHMARKS="$bench" "${extra[@]}")
  start=$SECONDS
  if ! cmake -S "$root" -B "$dir" "${flags[@]}" > "$dir.configure.log" 2>&1; then
    echo "FAIL configure $name: cmake ${flags[*]}"
    tail -20 "$dir.configure.log"
    failures+=("configure $name")
    continue
  fi
  line=$(printf '%-12s APP=%-3s TESTS=%-3s BENCHMARKS=%-3s configure %3ds' \
         "$name" "$app" "$tests" "$bench" $((SECONDS - start)))
  if [[ ",$build_list," == *",$name,"* ]]; then
    start=$SECONDS
    if ! cmake --build "$dir" -j"$jobs" > "$dir.build.log" 2>&1; then
      echo "FAIL build $name: cmake ${flags[*]} && cmake --build"
      grep -E 'error|Error' "$dir.build.log" | head -20
      failures+=("build $name")
      continue
    fi
    line+=$(printf ', build %4ds' $((SECONDS - start)))
    wrong=$(expect "$dir" "$app" twolink; expect "$dir" "$tests" tests/test_arm;
            expect "$dir" "$bench" bench/twolink_bench)
    if [ -n "$wrong" ]; then
      echo "FAIL $name: $wrong"
      failures+=("targets $name")
      continue
    fi
  fi
  echo "ok   $line"
done

# TWOLINK_WITH_IPOPT=OFF (configure only, the library alone): the core library then
# has no Ipopt source or link, and version.hpp says so (CI builds and tests it whole).
dir=$top/without-fallback
if ! cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DTWOLINK_BUILD_APP=OFF \
     -DTWOLINK_BUILD_TESTS=OFF -DTWOLINK_BUILD_BENCHMARKS=OFF -DTWOLINK_BUILD_EXAMPLES=OFF \
     -DTWOLINK_WITH_IPOPT=OFF "${extra[@]}" > "$dir.configure.log" 2>&1; then
  echo "FAIL configure no-ipopt: -DTWOLINK_WITH_IPOPT=OFF"
  tail -20 "$dir.configure.log"
  failures+=("configure no-ipopt")
elif ! grep -q 'kWithIpopt = false' "$dir/include/twolink/version.hpp" ||
     grep -q 'TWOLINK_WITH_IPOPT\|coin-or\|jerk/nlp\.cpp' "$dir/CMakeFiles/twolink.dir/build.make" \
       "$dir/CMakeFiles/twolink.dir/flags.make"; then
  echo "FAIL no-ipopt: the core library still has Ipopt (version.hpp or its build rules)"
  failures+=("no-ipopt")
else
  echo "ok   no-ipopt     TWOLINK_WITH_IPOPT=OFF: no Ipopt in the core library"
fi

[ "$keep" -eq 0 ] || echo "build folders: $top"
if [ ${#failures[@]} -gt 0 ]; then
  echo "check_build_options.sh: ${#failures[@]} failed: ${failures[*]}"
  exit 1
fi
echo "check_build_options.sh: all 8 combinations configure; built: ${build_list:-none}"
