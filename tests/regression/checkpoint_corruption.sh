#!/usr/bin/env bash
# Nothing silently wrong: a damaged checkpoint or snapshot is refused, naming the file and the dataset
# (io/hdf5_dataset.hpp: Fletcher-32 checksums on every chunk, checksummed object headers, a digest on
# every scalar string).
#
# 1. 30 single-byte flips spread over checkpoint.h5: each resume either is refused (exit 1, an error
#    naming the file) or, when the flip hit bytes the file does not use, ends bit for bit where the
#    resume of the undamaged checkpoint ends. None may change the result silently.
# 2. A flip inside the stored positions of the checkpoint and of the compact checkpoint is refused by
#    `run --resume`, and one in a snapshot read as a saved bed by `check`, naming the file and dataset.
set -euo pipefail
freeboard="$(realpath "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/small_dem_run.sh"
cd "$work"
write_small_dem_case case.toml 0.01 0.005
sed 's/end_time = 0.01/end_time = 0.0105/' case.toml > more.toml
"$freeboard" run case.toml --quiet > /dev/null
cp -r out clean
"$freeboard" run --resume clean more.toml --quiet > /dev/null

# Flips byte OFFSET of FILE (an offset of -1: the first byte of the chunk of dataset NAME).
flip() {
  /usr/bin/python3 - "$@" <<'PYTHON'
import sys, h5py
path, offset = sys.argv[1], int(sys.argv[2])
if offset < 0:
    with h5py.File(path, "r") as f:
        offset = f[sys.argv[3]].id.get_chunk_info(0).byte_offset
data = bytearray(open(path, "rb").read())
data[offset] ^= 0x5A
open(path, "wb").write(data)
PYTHON
}

# 1. The sweep.
size=$(stat -c %s out/checkpoint.h5)
refused=0
unchanged=0
for k in $(seq 1 30); do
  rm -rf damaged
  cp -r out damaged
  offset=$(( (k * 104729 + 17) % size ))
  flip damaged/checkpoint.h5 "$offset"
  set +e
  "$freeboard" run --resume damaged more.toml --quiet > damaged.txt 2> damaged.err
  code=$?
  set -e
  if [ "$code" -eq 0 ]; then
    same_particles clean/final.h5 damaged/final.h5 || fail "a flip at byte $offset changed the result silently"
    unchanged=$((unchanged + 1))
  else
    [ "$code" -eq 1 ] || fail "a flip at byte $offset: exit code $code, expected 1: $(cat damaged.err)"
    grep -q "^error: .*in file 'damaged/checkpoint.h5'" damaged.err ||
      fail "a flip at byte $offset: the refusal does not name the file: $(cat damaged.err)"
    refused=$((refused + 1))
  fi
done
echo "flips=30 refused=$refused unchanged=$unchanged"
[ "$refused" -ge 15 ] || fail "only $refused of 30 flips were detected: are the checksums written?"

# 2. Flips in the stored positions of a checkpoint, and of a compact one, refused by `run --resume`.
# Usage: refused_resume DIR: DIR's checkpoint damaged in its positions must be refused, naming the file.
refused_resume() {
  flip "$1/checkpoint.h5" -1 /checkpoint/particles/position
  set +e
  "$freeboard" run --resume "$1" more.toml --quiet > /dev/null 2> "$1.err"
  set -e
  grep -q "'/checkpoint/particles/position' in file '$1/checkpoint.h5': data error detected by Fletcher32" "$1.err" ||
    fail "a damaged checkpoint in $1: $(cat "$1.err")"
}
rm -rf damaged
cp -r out damaged
refused_resume damaged
"$freeboard" checkpoint compact out compact.h5 > /dev/null
mkdir -p carried
cp compact.h5 carried/checkpoint.h5
refused_resume carried
flip damaged/particles_000001.h5 -1 /particles/position
sed 's|^count = 500$|initial_bed = "damaged/particles_000001.h5"|' case.toml > from_bed.toml
set +e
"$freeboard" check from_bed.toml > /dev/null 2> from_bed.err
code=$?
set -e
[ "$code" -eq 1 ] || fail "check read a damaged saved bed: exit code $code: $(cat from_bed.err)"
grep -q "particles_000001.h5': data error detected by Fletcher32" from_bed.err || fail "check: $(cat from_bed.err)"
echo "checkpoint_corruption=passed"
