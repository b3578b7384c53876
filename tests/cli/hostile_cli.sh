#!/usr/bin/env bash
# The hostile inputs of issue 16, run through the real `petiolab` binary with
# bounded memory (ulimit -v, skipped under AddressSanitizer, which reserves
# terabytes of address space for its shadow) and a timeout per command. Each
# must end with the documented exit code and one clear line on stderr, within
# the limits, and leave the study it was given exactly as it was.
#   hostile_cli.sh PETIOLAB_BINARY SOURCE_DIR WORK_DIR [sanitized]
set -uo pipefail
bin="$1"
src="$2"
work="$3"
sanitized="${4:-}"
memory_kb=$((3 * 1024 * 1024))  # 3 GiB of address space
seconds=60
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fails=0

# run NAME EXPECTED_CODE PATTERN -- ARGS...: the exit code, "petiolab: error:"
# on stderr (for a failure) and PATTERN in the output (a warning of `section`
# or a problem listed by `study check` is on stdout).
run() {
  local name="$1" expected="$2" pattern="$3"
  shift 4
  local code
  (
    if [[ -z "$sanitized" ]]; then ulimit -v "$memory_kb"; fi
    exec timeout "$seconds" "$bin" "$@"
  ) >"$name.out" 2>"$name.err"
  code=$?
  local problem=""
  if [[ $code -eq 124 ]]; then problem="timed out after ${seconds} s"
  elif [[ $code -ne $expected ]]; then problem="exit $code, expected $expected"
  elif [[ $expected -ne 0 ]] && ! grep -q '^petiolab: error: ' "$name.err"; then problem="no 'petiolab: error:' line"
  # grep the files themselves: `cat | grep -q` under pipefail fails at random
  # when grep stops reading early and cat gets SIGPIPE.
  elif ! grep -q -- "$pattern" "$name.out" "$name.err"; then problem="the output lacks '$pattern'"
  elif grep -qE 'bad_alloc|Assertion|json.exception|terminate called' "$name.err"; then problem="raw internal error text"
  elif [[ $(cat "$name.out" "$name.err" | wc -L) -gt 1200 ]]; then problem="an output line longer than 1200 characters"
  fi
  if [[ -n "$problem" ]]; then
    echo "FAIL $name: $problem" >&2
    head -c 600 "$name.err" >&2
    echo >&2
    fails=$((fails + 1))
  else
    echo "ok   $name (exit $code)"
  fi
}

# A copy of the sample study, and a checksum of everything in it.
study_copy() {
  rm -rf "$1"
  cp -r "$src/resources/sample-study" "$1"
}
digest() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha256sum | sha256sum); }
intact() {
  if [[ "$(digest "$1")" != "$2" ]]; then
    echo "FAIL $3: the study $1 was changed" >&2
    fails=$((fails + 1))
  fi
}

sim=(simulate --test bending --preset study-calibrated)
run sim-resolution 1 "would need" -- "${sim[@]}" --resolution-mm 1e-3
# The preset sizes the spheres by the section (so many across): a 1 km radius
# needs no more spheres, but is far longer than the 70 mm specimen.
run sim-radius 1 "longer than two particle diameters" -- "${sim[@]}" --radius-mm 1e6
run sim-length 1 "would need" -- "${sim[@]}" --length-mm 1e9
run sim-negative-radius 2 "radius-mm" -- "${sim[@]}" --radius-mm -3
run sim-nan-end 2 "\-\-end" -- "${sim[@]}" --end nan
run sim-threads 2 "threads" -- "${sim[@]}" --threads -4

# Images: a PNG whose header claims 40000 x 40000 (the decoder would allocate
# 1.6 GB before finding no data), a real small one beside it in one batch.
printf '\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x9c\x40\x00\x00\x9c\x40\x08\x00\x00\x00\x00\x00\x00\x00\x00' >bomb.png
cp "$src/resources/sample-study/images/middle-section.png" good.png
cp "$src/resources/sample-study/images/middle-section.txt" good.txt
sed -i 's/^ImageName=.*/ImageName=good.png/' good.txt
run image-bomb 1 "megapixels" -- section bomb.png
run image-batch 1 "1 of 2 image(s)" -- section bomb.png good.png --json
if ! grep -q '"area_mm2"' image-batch.out; then
  echo "FAIL image-batch: the good image of the batch was not analysed" >&2
  fails=$((fails + 1))
fi
# A sidecar with the pixel size in the wrong unit (um written where nm belong).
cp good.png nm.png
sed 's/^PixelSize=.*/PixelSize=0.0105722/; s/^ImageName=.*/ImageName=nm.png/' good.txt >nm.txt
run image-sidecar-unit 0 "implausible section size" -- section nm.png
run image-tiny-pixel 0 "implausible section size" -- section good.png --pixel-size-um 1e-6
run image-folder 1 "found a folder" -- section .
run image-dev-zero 1 "not a regular file" -- section /dev/zero

# Text tables: a device, a FIFO (must not block), a 10 MB line.
run curve-dev-zero 1 "not a regular file" -- curve /dev/zero --kind torsion
mkfifo pipe.csv
run curve-fifo 1 "not a regular file" -- curve pipe.csv --kind torsion
{ printf 'Angle (°),Torque (N·mm)\n0,0\n'; head -c 10000000 /dev/zero | tr '\0' 'x'; printf '\n2,2\n'; } >long-line.csv
run curve-long-line 1 "long-line.csv:3" -- curve long-line.csv --kind torsion
run curve-missing 1 "file not found" -- curve no-such.csv --kind torsion

# Studies: each hostile study must be refused and left as it was.
study_copy escape
sed -i '0,/"curve_file": "[^"]*"/s//"curve_file": "..\/..\/..\/..\/etc\/passwd"/' escape/study.json
before=$(digest escape)
run study-escape-check 1 "leaves the study folder" -- study check escape
run study-escape-analyse 1 "leaves the study folder" -- study analyse escape
if grep -q 'root:' study-escape-check.out study-escape-check.err study-escape-analyse.err; then
  echo "FAIL study-escape: content of /etc/passwd in the output" >&2
  fails=$((fails + 1))
fi
intact escape "$before" study-escape

study_copy link
ln -sf /etc/passwd link/curves/end-I-L-1-torsion.csv
before=$(digest link)
run study-symlink 1 "resolves outside" -- study analyse link
intact link "$before" study-symlink

study_copy typed
sed -i '0,/"K_mm4": [0-9.e+-]*/s//"K_mm4": "x"/' typed/study.json
before=$(digest typed)
run study-mistyped-K 1 "expected a number" -- study check typed
run study-mistyped-K-analyse 1 "expected a number" -- study analyse typed
intact typed "$before" study-mistyped-K

run analyse-nan-K 2 "K-mm4" -- study analyse typed --K-mm4 nan

printf 'id,part,test,curve_file\nP1,tip,torsion,good.csv\n' >no-length.csv
printf 'Angle (°),Torque (N·mm)\n0,0\n1,0.1\n2,0.2\n' >good.csv
run import-no-length 1 "missing column 'length_mm'" -- study import no-length.csv --out imported
if [[ -e imported/study.json ]]; then
  echo "FAIL import-no-length: a study was written" >&2
  fails=$((fails + 1))
fi

printf 'A,B,y\n-1,-1,1e300\n1,-1,2e300\n-1,1,3e300\n1,1,4e300\n0,0,2e300\n' >huge.csv
run rsm-1e300 1 "overflow" -- rsm huge.csv --response y
run doe-center 2 "center" -- doe ccd --factors 3 --center -5
run doe-cube 2 "limit is 2^20" -- doe factorial --factors 30
mkdir -p overflow
printf '{\n  "schema_version": 1,\n  "title": 1e999\n}\n' >overflow/study.json
run json-overflow 1 "study.json:3:12" -- study check overflow

# Stopped by a signal (Ctrl-C, or a scheduler's SIGTERM) mid-run: the
# cooperative cancel, exit 130, its line on stderr, and no half-written output.
for sig in INT TERM; do
  "$bin" simulate --test bending --preset study-calibrated --out "signal-$sig" >"signal-$sig.out" 2>"signal-$sig.err" &
  pid=$!
  sleep 1
  kill -s "$sig" "$pid"
  wait "$pid"
  code=$?
  if [[ $code -ne 130 ]]; then
    echo "FAIL signal-$sig: exit $code, expected 130" >&2
    fails=$((fails + 1))
  elif ! grep -q "cancelled; files written before the cancel are intact" "signal-$sig.err"; then
    echo "FAIL signal-$sig: no cancel line on stderr" >&2
    fails=$((fails + 1))
  elif [[ -e "signal-$sig/bending_summary.json" ]]; then
    echo "FAIL signal-$sig: a summary was written" >&2
    fails=$((fails + 1))
  fi
done
exit $((fails > 0))
