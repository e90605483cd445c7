"""The post-eruption tracer layer on the bed surface: the "thin acetone layer" that Hartung et al. (2008)
explain, flagged as the reference asks (shared/reference/eruptions-vortices-validation.md, section 1.5:
"the tracer fraction within 2-3 d_p above y_s, outside the dome, at t_e + 2 d_b/u_b").

For each eruption of the table that `freeboard analyse eruptions` writes (eruptions.csv), in the gas frame
nearest t_L = t_e + 2 d_b / u_b (d_b, u_b the table's bubble_diameter_m and rise_velocity_m_per_s), on the
slab's mid-plane layer, over the columns of the PLIF window x_0 +- 3 w (cut at the walls; x_0, w the
table's apex and half-width):
  y_s(x)       the bed surface, the rule of the plot-eruption-plif command (docs/eruption-patterns.md);
  band B       the cells of the columns outside the dome (1 < |xi| <= 3, xi = (x - x_0) / w) whose centre
               lies in y_s < y <= y_s + h_L, h_L = max(3 d_p, dy): the reference's 3 d_p, or one cell where
               a cell is taller (the reference bed's cells are 3.6 mm, 3 d_p exactly, so B is the first
               cell row above the surface: a thinner layer is below what the grid resolves);
  freeboard F  the cells of all the window's columns above y_s;
with the tracer mass m = rho_g eps c V and the gas mass g = rho_g eps V of each cell:
  layer_fraction  f_L = m(B) / m(F)                       the share of the freeboard's tracer in the layer,
  enrichment      E   = (m(B) / g(B)) / (m(F) / g(F))    the layer's concentration over the freeboard's,
  coverage        C   = the share of B's columns whose band concentration m / g exceeds c_th (the
                        table's tracer_threshold, 0.2 x the bubble's largest c before t_e),
and the flag layer = 1 when the tracer lies as a layer: it covers the surface beside the dome (C >= 0.5,
--coverage) and is richer there than in the freeboard above (E > 1, --enrichment). A freeboard filled
evenly has E = 1, a plume above the apex C = 0: neither is a layer.

An eruption without a usable d_b or u_b, or whose t_L the frames do not reach yet (a run still going), is
listed with layer empty and the reason. Writes OUT_CSV (eruption, class, eruption_time_s, layer_time_s,
frame_time_s, band_height_m, band_columns, layer_fraction, enrichment, coverage, layer, reason) and prints
key=value lines. Bad input exits with 2 and names it.
Usage: surface_layer.py RUN_DIR ERUPTIONS_CSV PARTICLE_DIAMETER OUT_CSV [--coverage C] [--enrichment E]
       [--tracer NAME] [--from T]
       surface_layer.py --self-test"""
import argparse
import math
import os
import sys
import tempfile

import h5py
import numpy as np

from freeboard_analysis.output import save_text
from freeboard_analysis.command_line import script_main
from freeboard_analysis.errors import InputError
from freeboard_analysis.eruption_table import number, read_eruption_table
from freeboard_analysis.freeboard_h5 import read_gas
from freeboard_analysis.plot_eruption_plif import WINDOW_HALF_WIDTHS, frame_at, gas_frames, read_frame, write_frame
from freeboard_analysis.checks import Checks, exit_and_error, quietly

COLUMNS = ("eruption", "eruption_time_s", "apex_x_m", "half_width_m", "bubble_diameter_m", "rise_velocity_m_per_s",
           "tracer_threshold", "class")
CSV_HEADER = ("eruption,class,eruption_time_s,layer_time_s,frame_time_s,band_height_m,band_columns,layer_fraction,"
              "enrichment,coverage,layer,reason")


def mid_plane(path):
    """The slab's mid-plane cell layer, nz/2, of the gas frame at `path`."""
    return read_gas(path)["void_fraction"].shape[0] // 2


def layer_measures(frame, x0, w, band_height, threshold):
    """(band columns, f_L, E, C) of one frame (read_frame's planes)."""
    x, y, surface = frame["x"], frame["y"], frame["surface"]
    xi = (x - x0) / w
    in_window = (np.abs(xi) <= WINDOW_HALF_WIDTHS) & np.isfinite(surface)
    beside = in_window & (np.abs(xi) > 1.0)
    height = y[:, None] - np.where(np.isfinite(surface), surface, np.inf)[None, :]
    # Cell volumes are equal on the uniform grid, so they drop out of every ratio.
    gas = frame["density"] * frame["eps"]
    tracer = gas * frame["c"]
    freeboard = (height > 0.0) & in_window[None, :]
    band = (height > 0.0) & (height <= band_height) & beside[None, :]
    band_gas, band_tracer = (gas * band).sum(axis=0), (tracer * band).sum(axis=0)
    columns = np.nonzero(band_gas > 0.0)[0]
    freeboard_tracer = tracer[freeboard].sum()
    if len(columns) == 0 or freeboard_tracer <= 0.0:
        return len(columns), math.nan, math.nan, math.nan
    fraction = band_tracer.sum() / freeboard_tracer
    enrichment = (band_tracer.sum() / band_gas.sum()) / (freeboard_tracer / gas[freeboard].sum())
    coverage = float(np.mean(band_tracer[columns] / band_gas[columns] > threshold))
    return len(columns), fraction, enrichment, coverage


def analyse(options):
    """One output row per eruption of the table (t_e >= --from), and the key=value lines."""
    rows = read_eruption_table(options.eruptions, COLUMNS)
    frames = gas_frames(options.run_dir)
    lines, flagged, measured = [CSV_HEADER], 0, 0
    for row in rows:
        path = options.eruptions
        t_e = number(row, "eruption_time_s", path)
        if t_e < options.from_time:
            continue
        x0, w = number(row, "apex_x_m", path), number(row, "half_width_m", path)
        diameter, rise = number(row, "bubble_diameter_m", path), number(row, "rise_velocity_m_per_s", path)
        threshold = number(row, "tracer_threshold", path)
        start = [row["eruption"], row["class"], f"{t_e:.9g}"]
        if not (math.isfinite(diameter) and diameter > 0.0 and math.isfinite(rise) and rise > 0.0
                and math.isfinite(w) and w > 0.0 and math.isfinite(threshold)):
            lines.append(",".join(start + [""] * 8 + ["no usable d_b, u_b, w or c_th"]))
            continue
        layer_time = t_e + 2.0 * diameter / rise
        try:
            frame_time, frame_path = frame_at(frames, layer_time, options.run_dir)
        except InputError:
            lines.append(",".join(start + [f"{layer_time:.9g}"] + [""] * 7 + ["no frame at t_L yet"]))
            continue
        frame = read_frame(frame_path, options.tracer, mid_plane(frame_path))
        band_height = max(3.0 * options.particle_diameter, frame["spacing"][1])
        columns, fraction, enrichment, coverage = layer_measures(frame, x0, w, band_height, threshold)
        layer = int(coverage >= options.coverage and enrichment > options.enrichment) if math.isfinite(coverage) else 0
        measured += 1
        flagged += layer
        lines.append(",".join(start + [f"{value:.9g}" for value in (layer_time, frame_time, band_height)]
                              + [str(columns)] + [f"{value:.9g}" for value in (fraction, enrichment, coverage)]
                              + [str(layer), "" if math.isfinite(coverage) else "no tracer above the surface"]))
    save_text(options.out_csv, "\n".join(lines) + "\n")
    print(f"csv={options.out_csv}\neruptions_measured={measured}\neruptions_with_layer={flagged}")
    print(f"coverage_threshold={options.coverage:g}\nenrichment_threshold={options.enrichment:g}")
    return flagged, measured


def parse(argv):
    parser = argparse.ArgumentParser(prog="surface_layer.py", description="The post-eruption tracer layer on the bed surface.")
    parser.add_argument("run_dir", nargs="?")
    parser.add_argument("eruptions", nargs="?", help="eruptions.csv of freeboard analyse eruptions")
    parser.add_argument("particle_diameter", nargs="?", type=float, help="d_p [m]")
    parser.add_argument("out_csv", nargs="?")
    parser.add_argument("--coverage", type=float, default=0.5, help="least share of the band's columns above c_th (0.5)")
    parser.add_argument("--enrichment", type=float, default=1.0, help="E above which the layer is richer than the freeboard (1)")
    parser.add_argument("--tracer", help="tracer name (default: the first)")
    parser.add_argument("--from", dest="from_time", type=float, default=-math.inf, help="only eruptions with t_e >= this [s]")
    parser.add_argument("--self-test", action="store_true", help="check the measures on synthetic frames and exit")
    options = parser.parse_args(argv)
    if options.self_test:
        return options
    if options.out_csv is None:
        parser.error("RUN_DIR, ERUPTIONS_CSV, PARTICLE_DIAMETER and OUT_CSV are required")
    if not options.particle_diameter > 0.0:
        parser.error(f"PARTICLE_DIAMETER must be positive, got {options.particle_diameter}")
    if not 0.0 < options.coverage <= 1.0:
        parser.error(f"--coverage must lie in (0, 1], got {options.coverage}")
    if not options.enrichment > 0.0:
        parser.error(f"--enrichment must be positive, got {options.enrichment}")
    return options


def self_test():
    """Synthetic frames, 40 x 60 cells of 3 mm, a bed of eps = 0.45 up to y = 0.1 m (y_s = 0.09995 m by the
    surface rule), gas of uniform density, d_p = 1 mm (h_L = 3 mm: B is the row at 0.1005 m), an eruption
    at x_0 = 61.5 mm with w = 15.5 mm (window 15-108 mm: columns 5-35, of them 20 beside the dome; the
    bounds fall between cell centres), so that every measure has a closed form:
      - c = 0.5 in B alone: f_L = 1, E = n(F)/n(B) (eps = 1 above the bed), C = 1, a layer;
      - c = 0.5 in all of F: f_L = n(B)/n(F), E = 1, C = 1, no layer (the evenly filled freeboard);
      - c = 1 in a plume of 5 columns over the apex: f_L = 0, E = 0, C = 0, no layer;
      - the layer on one side only (10 of 20 columns): f_L = 1, E = n(F)/n(B) (B keeps its 20 columns),
        C = 0.5, a layer at --coverage 0.5, none at 0.6.
    A table without rise_velocity_m_per_s exits with 2 and names the column; an eruption whose t_L is past
    the last frame is listed with its reason."""
    h, nx, ny = 0.003, 40, 60
    x0, w = 0.0615, 0.0155
    x = (np.arange(nx) + 0.5) * h
    y = (np.arange(ny) + 0.5) * h
    window = np.abs((x - x0) / w) <= WINDOW_HALF_WIDTHS
    beside = window & (np.abs((x - x0) / w) > 1.0)
    band_row, freeboard_rows = 33, ny - 33
    # 1e-8 relative (Checks.near's default): the CSV holds 9 significant digits; the sums are exact to
    # round-off.
    checks = Checks()
    check = checks.near

    check("window columns", int(window.sum()), 31, 0)
    check("columns beside the dome", int(beside.sum()), 20, 0)
    n_band, n_freeboard = int(beside.sum()), int(window.sum()) * freeboard_rows
    void_fraction = np.where(y[:, None] < 0.1, 0.45, 1.0) * np.ones((ny, nx))
    layer = np.zeros((ny, nx))
    layer[band_row, beside] = 0.5
    even = np.where(y[:, None] > 0.1, 0.5, 0.0) * np.ones((ny, nx))
    plume = np.zeros((ny, nx))
    plume[band_row:, np.abs(x - x0) <= 2.5 * h] = 1.0
    one_side = layer.copy()
    one_side[:, x < x0] = 0.0
    cases = (("layer", layer, 0.5, (1.0, n_freeboard / n_band, 1.0, 1)),
             ("even", even, 0.5, (n_band / n_freeboard, 1.0, 1.0, 0)),
             ("plume", plume, 0.5, (0.0, 0.0, 0.0, 0)),
             ("one side", one_side, 0.5, (1.0, n_freeboard / n_band, 0.5, 1)),
             ("one side, coverage 0.6", one_side, 0.6, (1.0, n_freeboard / n_band, 0.5, 0)))
    with tempfile.TemporaryDirectory() as directory:
        for name, mass_fraction, coverage, expected in cases:
            run_dir = os.path.join(directory, name.replace(" ", "-").replace(",", ""))
            os.makedirs(run_dir)
            for frame in range(11):
                path = os.path.join(run_dir, f"gas_{frame:06d}.h5")
                write_frame(path, 0.01 * frame, (0.0, 0.0, 0.0), (h, h, 0.01), void_fraction[None], mass_fraction[None])
                with h5py.File(path, "r+") as file:
                    file["gas/density"][...] = 1.18   # write_frame's density is zero; the measures need gas
            table = os.path.join(run_dir, "eruptions.csv")
            # t_L = 0.02 + 2 x 0.03 / 1.0 = 0.08 s (frame 8); the second eruption's t_L = 0.09 + 0.06 s is past 0.10 s.
            save_text(table, ",".join(COLUMNS) + f"\n0,0.02,{x0},{w},0.03,1.0,0.2,P2\n1,0.09,{x0},{w},0.03,1.0,0.2,P2\n")
            out = os.path.join(run_dir, "layer.csv")
            flagged, measured = quietly(analyse, parse([run_dir, table, "0.001", out, "--coverage", str(coverage)]))
            result = np.genfromtxt(out, delimiter=",", names=True, dtype=None, encoding=None)
            first = result[0]
            check(f"{name}: eruptions measured", measured, 1, 0)
            check(f"{name}: t_L", first["layer_time_s"], 0.08)
            check(f"{name}: band height", first["band_height_m"], 0.003)
            check(f"{name}: band columns", first["band_columns"], n_band, 0)
            for column, value in zip(("layer_fraction", "enrichment", "coverage", "layer"), expected):
                check(f"{name}: {column}", first[column], value)
            check(f"{name}: flagged", flagged, expected[3], 0)
            if result[1]["reason"] != "no frame at t_L yet":
                checks.fail(f"{name}: the late eruption's reason is {result[1]['reason']!r}")
        broken = os.path.join(directory, "broken.csv")
        save_text(broken, "eruption,eruption_time_s,apex_x_m,half_width_m,bubble_diameter_m,tracer_threshold,class\n"
                          f"0,0.02,{x0},{w},0.03,0.2,P2\n")
        out = os.path.join(directory, "x.csv")
        code, message = exit_and_error(main, [os.path.join(directory, "layer"), broken, "0.001", out])
        if code != 2 or "rise_velocity_m_per_s" not in message or os.path.exists(out):
            checks.fail(f"missing column: exit {code}, stderr {message.strip()!r}")
    return checks.report()


def main(argv):
    return script_main("surface_layer.py", parse, analyse, self_test, argv)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
