# Shared by the shell tests of a run folder (sourced): `fail`, the small particle-only case they run,
# and the bitwise comparison of two saved beds.
fail() { echo "FAILED: $*" >&2; exit 1; }
export OMP_NUM_THREADS=1

# Writes FILE: 500 particles settling in a 20 x 40 x 9.6 mm box until END_TIME [s], into the folder out,
# with snapshots every 5 ms and checkpoints every CHECKPOINT_INTERVAL [s].
write_small_dem_case() {
  cat > "$1" <<TOML
[run]
model = "dem"
end_time = $2
[domain]
size = [0.02, 0.04, 0.0096]
[particles]
count = 500
fill_box_max = [0.02, 0.04, 0.0096]
[output]
directory = "out"
snapshot_interval = 0.005
checkpoint_interval = $3
TOML
}

# Whether the /particles datasets of the two HDF5 files are equal, bit for bit.
same_particles() {
  /usr/bin/python3 - "$1" "$2" <<'PYTHON'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
    names = sorted(a["particles"].keys())
    sys.exit(0 if names == sorted(b["particles"].keys()) and
             all(np.array_equal(a["particles"][n][()], b["particles"][n][()]) for n in names) else 1)
PYTHON
}
