"""PLIF-like pictures of erupting bubbles, the reference's "PLIF-like image mode"
(shared/reference/eruptions-vortices-validation.md, section 1.5), for docs/validation.md: a typical eruption
of each release class, seen as a PLIF camera would see the tagged orifice gas (the acetone of the experiment).

For each chosen eruption of the table that `freeboard analyse eruptions` writes (eruptions.csv), one row of
panels at t_e + k tau (k = -1, 0, 1, 2 by default), each from the gas frame nearest that time: the tracer
mass fraction c averaged over the cell layers of a 3D run (like a light sheet integrating over the bed
thickness; --layer K for cell layer K alone, nz/2 being the slab's mid-plane), the contour c = c_th,
the bubble outline (void fraction 0.8), the bed surface y_s(x) (per column the highest y where 1 - eps > 0.1, linear between cell centres,
the rule of docs/eruption-patterns.md) and the dome apex x_0 and half-width w of the table. The window is
x_0 +- 3 w (cut at the walls) by the bottom of the dome's bubble in the last frame before t_e to 0.1 m
above the apex.

Per panel, the counts the reference asks for: the connected (4-neighbour) regions of c > c_th inside the
window and above the bed surface (the freeboard that a PLIF camera sees; --region window counts the whole
window), and for each, with c as the weight (PLIF intensity is proportional to concentration):
  centroid  xi_c = (sum c x / sum c - x_0) / w,   eta_c = (sum c y / sum c - y_apex) / w,
  second central moments  m_xixi = sum c (x - x_c)^2 / (w^2 sum c), m_etaeta, m_xieta likewise,
with y_apex the table's apex_height_m (the pre-eruption surface over the apex). One central blob points to
P1/P2, a thin layer hugging the dome to P3, two lateral lobes to P5 (reference, section 1.5).

Chosen eruptions: with --eruption N that one; otherwise for each class present the eruption whose features
(R, F_c, F_s, H, A, F_pre) are nearest, in Euclidean distance, to the class's medians (the earlier
eruption on a tie). c_th is the table's tracer_threshold (0.2 x the largest c in the bubble before t_e)
unless --threshold sets it. Frames are RUN_DIR/gas_NNNNNN.h5, or the snapshots particles_NNNNNN.h5 when
there are none (as analyse eruptions reads them); a frame counts when it lies within half a frame interval
of the wanted time. Not done here: vectors, any re-detection of the dome (the table's x_0, w and t_e are
used as they are); plot-plif draws one whole snapshot.

Writes OUT_PREFIX.png and OUT_PREFIX.csv (one row per component: eruption, class, offset_tau,
target_time_s, frame_time_s, frame, tracer_threshold, n_components, component (0 = the largest sum of c;
-1 with NaN values for a panel without components), n_cells, area_m2, mean_mass_fraction, xi_c, eta_c,
m_xixi, m_etaeta, m_xieta); with --per-class one pair OUT_PREFIX-CLASS.png/.csv per class. Prints key=value
lines. Bad input (a missing file, column, eruption or frame) exits with 2 and names it."""
import glob
import math
import os
import tempfile

import h5py
from matplotlib.colors import LinearSegmentedColormap
from matplotlib.lines import Line2D
import numpy as np

from freeboard_analysis.checks import Checks, exit_and_error, quietly
from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.errors import InputError
from freeboard_analysis.eruption_table import number, read_eruption_table
from freeboard_analysis.freeboard_h5 import read_gas, read_gas_time, read_tracers
from freeboard_analysis.layers import add_layer_option, plane
from freeboard_analysis.output import pyplot, save_figure, save_text
from freeboard_analysis.regions import regions

COMMAND = "plot-eruption-plif"
SUMMARY = "PLIF-like pictures and tracer counts of a typical eruption per class (PNG, CSV)"

BUBBLE_VOID_FRACTION = 0.8       # the bubble threshold of the diagnostics (void_threshold)
SURFACE_SOLIDS_FRACTION = 0.1    # surface_solids_fraction of the diagnostics
WINDOW_HALF_WIDTHS = 3.0         # the window is x_0 +- 3 w
WINDOW_ABOVE_APEX = 0.1          # [m] the window's top above the apex
WINDOW_MARGIN_CELLS = 4          # the window's bottom this many cells under the bubble's
FEATURES = ("R", "F_c", "F_s", "H", "A", "F_pre")
BASE_COLUMNS = ("eruption", "eruption_time_s", "apex_x_m", "apex_height_m", "half_width_m", "class")
# Black for no tracer through green to white, the look of a PLIF camera with a green filter.
PLIF_COLOURS = LinearSegmentedColormap.from_list("plif", ["#000000", "#0b4a1e", "#20a846", "#a8f0a0", "#ffffff"])
CSV_HEADER = ("eruption,class,offset_tau,target_time_s,frame_time_s,frame,tracer_threshold,n_components,component,"
              "n_cells,area_m2,mean_mass_fraction,xi_c,eta_c,m_xixi,m_etaeta,m_xieta")


def read_table(path, need_features, need_threshold):
    """Rows of an eruption table as dicts of strings; checks the columns this script reads."""
    needed = list(BASE_COLUMNS) + (list(FEATURES) if need_features else []) + (["tracer_threshold"] if need_threshold else [])
    return read_eruption_table(path, needed)


def typical_eruptions(rows, path):
    """For each class present (in order of first appearance), the row whose features are nearest to the
    class's medians; features that are NaN in a row (no-release) are left out of its distance."""
    chosen = []
    for name in dict.fromkeys(row["class"] for row in rows):
        members = [row for row in rows if row["class"] == name]
        # An eruption whose window the run has not finished yet is chosen only when its class has no other.
        complete = [row for row in members if row.get("window_complete", "1").strip() != "0"]
        members = complete or members
        features = np.array([[number(row, feature, path) for feature in FEATURES] for row in members])
        with np.errstate(all="ignore"):
            median = np.nanmedian(features, axis=0) if np.isfinite(features).any() else features[0]
        distance = np.nansum((features - median) ** 2, axis=1)
        chosen.append(members[int(np.argmin(distance))])
    return chosen


def gas_frames(run_dir):
    """(time [s], path) of the run's gas frames, by time; snapshots when there are no gas frames."""
    paths = sorted(glob.glob(os.path.join(run_dir, "gas_[0-9]*.h5")))
    if not paths:
        paths = sorted(glob.glob(os.path.join(run_dir, "particles_[0-9]*.h5")))
    if not paths:
        raise InputError(f"{run_dir}: no gas frames (gas_NNNNNN.h5) and no snapshots (particles_NNNNNN.h5)")
    frames = []
    for path in paths:
        try:
            frames.append((read_gas_time(path), path))
        except InputError as error:
            raise InputError(f"not a gas frame: {error}") from None
    return sorted(frames)


def frame_at(frames, time, run_dir):
    """The frame nearest `time` [s]; an error when none lies within half a frame interval."""
    times = np.array([t for t, _ in frames])
    interval = float(np.median(np.diff(times))) if len(times) > 1 else 0.0
    nearest = int(np.argmin(np.abs(times - time)))
    if abs(times[nearest] - time) > 0.5 * interval + 1e-9:
        raise InputError(f"{run_dir}: no gas frame at t = {time:.4f} s (frames cover {times[0]:.4f}-{times[-1]:.4f} s "
                         f"every {interval:.4g} s; nearest {times[nearest]:.4f} s)")
    return frames[nearest]


def bed_surface(void_fraction, y):
    """y_s [m] per column: the highest y where 1 - eps > 0.1, linear between cell centres (NaN for a
    column without solids; the top cell centre when the bed fills the column)."""
    solid = 1.0 - void_fraction
    surface = np.full(solid.shape[1], math.nan)
    for i in range(solid.shape[1]):
        dense = np.nonzero(solid[:, i] > SURFACE_SOLIDS_FRACTION)[0]
        if len(dense) == 0:
            continue
        j = dense[-1]
        if j == len(y) - 1:
            surface[i] = y[j]
            continue
        weight = (solid[j, i] - SURFACE_SOLIDS_FRACTION) / (solid[j, i] - solid[j + 1, i])
        surface[i] = y[j] + weight * (y[j + 1] - y[j])
    return surface


def tracer_components(mass_fraction, inside, threshold, x, y, dome):
    """The 4-connected regions of c > threshold among the cells `inside` (ny, nx), largest sum of c
    first: n_cells, mean c, centroid (xi_c, eta_c) and second moments in half-widths (see the header)."""
    labels, count = regions((mass_fraction > threshold) & inside)
    grid_x, grid_y = np.meshgrid(x, y)
    components = []
    for label in range(1, count + 1):
        cells = labels == label
        weight = mass_fraction[cells]
        total = weight.sum()
        centre_x = (weight * grid_x[cells]).sum() / total
        centre_y = (weight * grid_y[cells]).sum() / total
        dx = (grid_x[cells] - centre_x) / dome["w"]
        dy = (grid_y[cells] - centre_y) / dome["w"]
        components.append({
            "n_cells": int(cells.sum()), "sum": total, "mean": total / cells.sum(),
            "xi_c": (centre_x - dome["x0"]) / dome["w"], "eta_c": (centre_y - dome["y_apex"]) / dome["w"],
            "m_xixi": (weight * dx * dx).sum() / total, "m_etaeta": (weight * dy * dy).sum() / total,
            "m_xieta": (weight * dx * dy).sum() / total})
    return sorted(components, key=lambda component: -component["sum"])


def bubble_bottom(void_fraction, x, y, dome, spacing_y):
    """The bottom [m] of the dome's bubble: of the closed regions of eps > 0.8 (not reaching the top
    row) with a cell in |x - x_0| <= w, the one reaching highest; None without one."""
    labels, count = regions(void_fraction > BUBBLE_VOID_FRACTION)
    open_to_top = set(labels[-1][labels[-1] > 0])
    under_dome = np.abs(x - dome["x0"]) <= dome["w"]
    best, best_top = None, -1
    for label in range(1, count + 1):
        cells = labels == label
        if label in open_to_top or not cells[:, under_dome].any():
            continue
        top = np.nonzero(cells.any(axis=1))[0][-1]
        if top > best_top:
            best, best_top = cells, top
    if best is None:
        return None
    return y[np.nonzero(best.any(axis=1))[0][0]] - 0.5 * spacing_y


def eruption_dome(row, path):
    dome = {"id": row["eruption"], "class": row["class"], "class_name": row.get("class_name", ""),
            "t_e": number(row, "eruption_time_s", path), "x0": number(row, "apex_x_m", path),
            "y_apex": number(row, "apex_height_m", path), "w": number(row, "half_width_m", path),
            "diameter": number(row, "bubble_diameter_m", path) if "bubble_diameter_m" in row else math.nan,
            "threshold": number(row, "tracer_threshold", path) if "tracer_threshold" in row else math.nan}
    for key in ("t_e", "x0", "y_apex", "w"):
        if not math.isfinite(dome[key]) or (key == "w" and dome[key] <= 0.0):
            raise InputError(f"{path}: eruption {dome['id']} has no usable {key} ({dome[key]})")
    return dome


def read_frame(path, tracer, layer=None):
    """The camera's view of one frame: time, x, y, spacing, c, eps and gas density planes (layer `layer`,
    or with None the depth average), and the bed surface."""
    gas = read_gas(path)
    tracers = read_tracers(path)
    if not tracers:
        raise InputError(f"{path}: no tracer fields (/gas/tracer_names)")
    name = tracer or next(iter(tracers))
    if name not in tracers:
        raise InputError(f"{path}: no tracer '{name}' (the file has {', '.join(tracers)})")
    void_fraction = plane(gas["void_fraction"], layer, path)
    void_fraction_layers = gas["void_fraction"].shape[0]
    return {"path": path, "time": gas["time"], "x": gas["x"], "y": gas["y"], "spacing": gas["spacing"],
            "origin": gas["origin"], "cells": gas["cells"], "tracer": name, "n_layers": void_fraction_layers,
            "c": plane(tracers[name], layer, path), "eps": void_fraction, "density": plane(gas["density"], layer, path),
            "surface": bed_surface(void_fraction, gas["y"])}


def window(dome, frames, before):
    """(x_low, x_high, y_low, y_high) [m] of the panels of one eruption: x_0 +- 3 w cut at the walls, from
    a few cells under the bubble's bottom in `before` (the last frame before t_e, or None) to 0.1 m above
    the apex; without that frame or bubble the bottom is y_apex - d_b - w from the table (or y_apex - 3 w)."""
    first = frames[0]
    x_low = first["origin"][0]
    x_high = x_low + first["cells"][0] * first["spacing"][0]
    y_high_domain = first["origin"][1] + first["cells"][1] * first["spacing"][1]
    bottom = None if before is None else bubble_bottom(before["eps"], before["x"], before["y"], dome, before["spacing"][1])
    if bottom is not None:
        y_low = bottom - WINDOW_MARGIN_CELLS * first["spacing"][1]
    elif math.isfinite(dome["diameter"]):
        y_low = dome["y_apex"] - dome["diameter"] - dome["w"]
    else:
        y_low = dome["y_apex"] - 3 * dome["w"]
    return (max(x_low, dome["x0"] - WINDOW_HALF_WIDTHS * dome["w"]), min(x_high, dome["x0"] + WINDOW_HALF_WIDTHS * dome["w"]),
            max(first["origin"][1], y_low), min(y_high_domain, dome["y_apex"] + WINDOW_ABOVE_APEX))


def panel_cells(frame, box, region):
    """Cells the counts see: centres inside the window and, for region 'freeboard', above y_s."""
    x, y = frame["x"], frame["y"]
    inside = ((x[None, :] >= box[0]) & (x[None, :] <= box[1]) & (y[:, None] >= box[2]) & (y[:, None] <= box[3]))
    if region == "freeboard":
        surface = np.where(np.isnan(frame["surface"]), -np.inf, frame["surface"])
        inside &= y[:, None] > surface[None, :]
    return inside


def draw_panel(axes, frame, dome, box, threshold, components, label):
    """One PLIF-like panel; returns the colour mesh for the colour bar."""
    x, y, spacing = frame["x"], frame["y"], frame["spacing"]
    edges_x = frame["origin"][0] + np.arange(len(x) + 1) * spacing[0]
    edges_y = frame["origin"][1] + np.arange(len(y) + 1) * spacing[1]
    image = axes.pcolormesh(edges_x, edges_y, frame["c"], cmap=PLIF_COLOURS, vmin=0.0, vmax=1.0, shading="flat")
    if frame["c"].min() < threshold < frame["c"].max():
        axes.contour(x, y, frame["c"], levels=[threshold], colors="white", linewidths=0.9, linestyles="--")
    if frame["eps"].min() < BUBBLE_VOID_FRACTION < frame["eps"].max():
        axes.contour(x, y, frame["eps"], levels=[BUBBLE_VOID_FRACTION], colors="#ff4fd8", linewidths=1.2)
    axes.plot(x, frame["surface"], color="orange", linewidth=1.4)
    for offset, style in ((-1.0, ":"), (0.0, "-"), (1.0, ":")):
        axes.axvline(dome["x0"] + offset * dome["w"], color="#ffe14d", linewidth=0.8, linestyle=style, alpha=0.8)
    axes.plot([dome["x0"]], [dome["y_apex"]], marker="v", color="#ffe14d", markersize=7, markeredgecolor="black")
    for component in components:
        axes.plot(dome["x0"] + component["xi_c"] * dome["w"], dome["y_apex"] + component["eta_c"] * dome["w"],
                  marker="+", color="red", markersize=9, markeredgewidth=1.5)
    axes.set_xlim(box[0], box[1])
    axes.set_ylim(box[2], box[3])
    axes.set_aspect("equal")
    axes.set_title(f"{label}\nt = {frame['time']:.3f} s, {len(components)} component(s)", fontsize=9)
    axes.tick_params(labelsize=8)
    return image


def render(domes, options, frames, out_prefix):
    """The figure and CSV of `domes` (one row of panels each); returns per-eruption component counts."""
    offsets = options.offsets
    rows_out = []
    counts = {}
    views = []
    for dome in domes:
        threshold = options.threshold if options.threshold is not None else dome["threshold"]
        if not math.isfinite(threshold):
            raise InputError(f"{options.eruptions}: eruption {dome['id']} has no tracer_threshold; set --threshold")
        row_frames = []
        for k in offsets:
            time, path = frame_at(frames, dome["t_e"] + k * options.tau, options.run_dir)
            row_frames.append(read_frame(path, options.tracer, options.layer))
        earlier = [path for time, path in frames if time < dome["t_e"] - 1e-9]
        before = read_frame(earlier[-1], options.tracer, options.layer) if earlier else None
        views.append((dome, threshold, row_frames, window(dome, row_frames, before)))

    n_columns = len(offsets)
    box = views[0][3]
    panel_width = 2.8
    panel_height = float(np.clip(panel_width * (box[3] - box[2]) / (box[1] - box[0]), 1.5, 5.0)) + 0.3
    plt = pyplot()
    figure, axes_grid = plt.subplots(len(views), n_columns, figsize=(panel_width * n_columns + 1.2, panel_height * len(views) + 0.5),
                                     squeeze=False, constrained_layout=True)
    image = None
    for r, (dome, threshold, row_frames, box) in enumerate(views):
        counts[dome["id"]] = []
        for column, (k, frame) in enumerate(zip(offsets, row_frames)):
            inside = panel_cells(frame, box, options.region)
            components = tracer_components(frame["c"], inside, threshold, frame["x"], frame["y"], dome)
            counts[dome["id"]].append(len(components))
            label = "t_e" if k == 0 else f"t_e {'+' if k > 0 else '-'} {abs(k):g} tau"
            axes = axes_grid[r][column]
            image = draw_panel(axes, frame, dome, box, threshold, components, label)
            if column == 0:
                axes.set_ylabel(f"eruption {dome['id']}: {dome['class']} {dome['class_name']}\ny [m]", fontsize=9)
            if r == len(views) - 1:
                axes.set_xlabel("x [m]", fontsize=9)
            common = [dome["id"], dome["class"], f"{k:g}", f"{dome['t_e'] + k * options.tau:.9g}", f"{frame['time']:.9g}",
                      os.path.basename(frame["path"]), f"{threshold:.9g}", str(len(components))]
            area = frame["spacing"][0] * frame["spacing"][1]
            for index, component in enumerate(components):
                rows_out.append(common + [str(index), str(component["n_cells"])] + [f"{value:.9g}" for value in (
                    component["n_cells"] * area, component["mean"], component["xi_c"], component["eta_c"],
                    component["m_xixi"], component["m_etaeta"], component["m_xieta"])])
            if not components:
                rows_out.append(common + ["-1", "0"] + ["nan"] * 7)
    n_layers = views[0][2][0]["n_layers"]
    mode = f"layer {options.layer}" if options.layer is not None else ("depth-averaged" if n_layers > 1 else "mid-plane")
    figure.suptitle(f"{views[0][2][0]['tracer']} mass fraction c ({mode}), tau = {options.tau:g} s; "
                    f"counts: c > c_th in the window{' above the bed surface' if options.region == 'freeboard' else ''}",
                    fontsize=10)
    handles = [Line2D([], [], color="white", linestyle="--", label="c = c_th"),
               Line2D([], [], color="#ff4fd8", label="bubble, eps = 0.8"),
               Line2D([], [], color="orange", label="bed surface (1 - eps = 0.1)"),
               Line2D([], [], color="#ffe14d", marker="v", markeredgecolor="black", label="apex x_0 (table), x_0 +- w dotted"),
               Line2D([], [], color="red", marker="+", linestyle="", label="component centroids")]
    legend = figure.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, bbox_to_anchor=(0.5, -0.06))
    legend.get_frame().set_facecolor("#dddddd")
    figure.colorbar(image, ax=axes_grid, label="tracer mass fraction c [-]", shrink=0.8)
    save_figure(figure, out_prefix + ".png")
    plt.close(figure)
    save_text(out_prefix + ".csv", CSV_HEADER + "\n" + "".join(",".join(row) + "\n" for row in rows_out))
    return counts


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("run_dir", metavar="RUN_DIR", help="the run folder with gas frames or snapshots")
    parser.add_argument("eruptions", metavar="ERUPTIONS_CSV", help="eruptions.csv of freeboard analyse eruptions")
    parser.add_argument("out_prefix", metavar="OUT_PREFIX", help="writes OUT_PREFIX.png and OUT_PREFIX.csv")
    parser.add_argument("--eruption", help="just this eruption (its number in the table's eruption column)")
    parser.add_argument("--threshold", type=float, help="c_th for every eruption (default: the table's tracer_threshold)")
    parser.add_argument("--tau", type=float, default=0.02, help="panel spacing [s] (default 0.02)")
    parser.add_argument("--offsets", type=float, nargs="+", default=[-1.0, 0.0, 1.0, 2.0], help="panel times t_e + k tau")
    parser.add_argument("--per-class", action="store_true", help="one figure and CSV per class, OUT_PREFIX-CLASS")
    add_layer_option(parser)
    parser.add_argument("--depth-average", action="store_true",
                        help="the depth average over the cell layers (the default; not with --layer)")
    parser.add_argument("--region", choices=("freeboard", "window"), default="freeboard",
                        help="cells the counts see: above the bed surface (default) or the whole window")
    parser.add_argument("--tracer", help="tracer name (default: the first)")
    options = parser.parse_args(argv)
    if options.depth_average and options.layer is not None:
        parser.error("--depth-average and --layer exclude each other")
    if options.tau <= 0.0:
        parser.error(f"--tau must be positive, got {options.tau}")
    if options.threshold is not None and not 0.0 < options.threshold < 1.0:
        parser.error(f"--threshold must lie in (0, 1), got {options.threshold}")
    return options


def run(options):
    """Chooses the eruptions, renders and prints key=value lines."""
    rows = read_table(options.eruptions, need_features=options.eruption is None, need_threshold=options.threshold is None)
    if options.eruption is not None:
        rows = [row for row in rows if row["eruption"].strip() == options.eruption.strip()]
        if not rows:
            raise InputError(f"{options.eruptions}: no eruption {options.eruption} in the eruption column")
        chosen = rows
    else:
        chosen = typical_eruptions(rows, options.eruptions)
    domes = [eruption_dome(row, options.eruptions) for row in chosen]
    frames = gas_frames(options.run_dir)
    if options.eruption is None:
        # A typical eruption whose panels reach past the run's last frame (a run still going) is left
        # out and named, rather than stopping the other classes' pictures.
        def has_frames(dome):
            try:
                for k in options.offsets:
                    frame_at(frames, dome["t_e"] + k * options.tau, options.run_dir)
            except InputError:
                return False
            return True
        for dome in domes:
            if not has_frames(dome):
                print(f"skipped_eruption_{dome['id']}=no frames yet for its panels ({dome['class']})")
        domes = [dome for dome in domes if has_frames(dome)]
        if not domes:
            raise InputError(f"{options.run_dir}: no gas frame for every panel of any chosen eruption yet")
    groups = [(f"{options.out_prefix}-{dome['class']}", [dome]) for dome in domes] if options.per_class \
        else [(options.out_prefix, domes)]
    figures, tables, counts = [], [], {}
    for prefix, group in groups:
        counts.update(render(group, options, frames, prefix))
        figures.append(prefix + ".png")
        tables.append(prefix + ".csv")
    print(f"figure={','.join(figures)}\ncsv={','.join(tables)}")
    print(f"eruptions={','.join(dome['id'] for dome in domes)}\nclasses={','.join(dome['class'] for dome in domes)}")
    print(f"offsets_tau={','.join(f'{k:g}' for k in options.offsets)}\ntau_s={options.tau:g}")
    for dome in domes:
        print(f"components_eruption_{dome['id']}={','.join(str(n) for n in counts[dome['id']])}")
    return counts


def write_frame(path, time, origin, spacing, void_fraction, mass_fraction):
    """A gas frame in Freeboard's layout (src/io/README.md), zero velocities and pressure."""
    nz, ny, nx = void_fraction.shape
    with h5py.File(path, "w") as file:
        group = file.create_group("gas")
        group.attrs["time"] = time
        group["cells"] = np.array([nx, ny, nz])
        group["origin"] = np.asarray(origin, dtype=float)
        group["spacing"] = np.asarray(spacing, dtype=float)
        group["void_fraction"] = void_fraction
        for name in ("pressure", "density"):
            group[name] = np.zeros_like(void_fraction)
        for name in ("interstitial_velocity", "superficial_velocity"):
            group[name] = np.zeros(void_fraction.shape + (3,))
        group["velocity_x"] = np.zeros((nz, ny, nx + 1))
        group["velocity_y"] = np.zeros((nz, ny + 1, nx))
        group["velocity_z"] = np.zeros((nz + 1, ny, nx))
        group["tracer_names"] = np.array([b"orifice_gas"])
        group["tracer_orifice_gas"] = mass_fraction


def self_test():
    """Synthetic frames, 40 x 60 cells of 3 mm, a bed to y = 0.1 m with a 30 mm bubble and two uniform
    3 x 3-cell tracer blobs of c = 1 above it, centred at x_0 -+ w, 4 and 6 cells above the apex: the
    counts must be 2 in every panel, the centroids at xi = -1 and +1 and eta = 12 mm/w and 18 mm/w,
    and each blob's second moments (2/3) h^2/w^2 along both axes (the variance of the cell centres
    -h, 0, h), all to the CSV's 9 digits. In a 3-layer slab with the blobs only in the middle layer,
    --layer 1 (the mid-plane) sees c = 1 and the depth average (the default) c = 1/3, both above
    c_th = 0.2. A table without half_width_m
    must exit with 2 and name the column, a time without a frame must exit with 2."""
    h, nx, ny = 0.003, 40, 60
    x0, w, y_apex = 0.0615, 0.015, 0.1
    x = (np.arange(nx) + 0.5) * h
    y = (np.arange(ny) + 0.5) * h
    # 1e-8 relative (Checks.near's default): the CSV holds 9 significant digits; the sums themselves are
    # exact to round-off.
    checks = Checks()
    check = checks.near

    with tempfile.TemporaryDirectory() as directory:
        for nz, layer in ((1, 0), (3, 1)):
            run_dir = os.path.join(directory, f"run-{nz}")
            os.makedirs(run_dir)
            void_fraction = np.where(y[:, None] < y_apex, 0.45, 1.0) * np.ones((ny, nx))
            void_fraction[np.hypot(x[None, :] - x0, y[:, None] - 0.075) < 0.015] = 1.0
            mass_fraction = np.zeros((nz, ny, nx))
            centre_row = int(round((y_apex + 0.012) / h - 0.5))
            for column, row in ((int(round((x0 - w) / h - 0.5)), centre_row), (int(round((x0 + w) / h - 0.5)), centre_row + 2)):
                mass_fraction[layer, row - 1:row + 2, column - 1:column + 2] = 1.0
            for frame in range(11):
                write_frame(os.path.join(run_dir, f"gas_{frame:06d}.h5"), 0.01 * frame, (0.0, 0.0, 0.0), (h, h, 0.01),
                            np.repeat(void_fraction[None], nz, axis=0), mass_fraction)
            table = os.path.join(run_dir, "eruptions.csv")
            columns = "eruption,eruption_time_s,apex_x_m,apex_height_m,half_width_m,class,class_name,tracer_threshold," + ",".join(FEATURES)
            save_text(table, columns + f"\n0,0.04,{x0},{y_apex},{w},P2,apex-biased,0.2,0.3,0.6,0.1,0.7,0,0.5\n")
            for depth_average in ((False, True) if nz > 1 else (False,)):
                prefix = os.path.join(run_dir, "plif-average" if depth_average else "plif")
                arguments = [run_dir, table, prefix] + ([] if depth_average or nz == 1 else ["--layer", str(layer)])
                quietly(run, parse(arguments))
                result = np.genfromtxt(prefix + ".csv", delimiter=",", names=True, dtype=None, encoding=None)
                case = f"nz={nz}{' depth-averaged' if depth_average else ''}"
                check(f"{case}: panels", len(set(result["offset_tau"])), 4, 0)
                check(f"{case}: least components", int(result["n_components"].min()), 2, 0)
                check(f"{case}: most components", int(result["n_components"].max()), 2, 0)
                for xi, eta in ((-1.0, (y[centre_row] - y_apex) / w), (1.0, (y[centre_row + 2] - y_apex) / w)):
                    # Equal blobs: the order by sum of c is not fixed, so match each expectation by xi.
                    picked = result[np.isclose(result["xi_c"], xi, atol=1e-6)]
                    check(f"{case}: rows with xi_c = {xi}", len(picked), 4, 0)
                    for r in picked:
                        check(f"{case}: xi_c", r["xi_c"], xi)
                        check(f"{case}: eta_c", r["eta_c"], eta)
                        check(f"{case}: m_xixi", r["m_xixi"], (2.0 / 3.0) * h * h / (w * w))
                        check(f"{case}: m_etaeta", r["m_etaeta"], (2.0 / 3.0) * h * h / (w * w))
                        check(f"{case}: m_xieta", r["m_xieta"], 0.0)
                        check(f"{case}: mean c", r["mean_mass_fraction"], 1.0 / 3.0 if depth_average else 1.0)
                        check(f"{case}: n_cells", r["n_cells"], 9, 0)
        run_dir = os.path.join(directory, "run-1")
        broken = os.path.join(directory, "broken.csv")
        save_text(broken, "eruption,eruption_time_s,apex_x_m,apex_height_m,class\n0,0.04,0.06,0.1,P2\n")
        for name, arguments, needle in (
                ("missing column", [run_dir, broken, os.path.join(directory, "x"), "--eruption", "0", "--threshold", "0.2"], "half_width_m"),
                ("missing frame", [run_dir, os.path.join(run_dir, "eruptions.csv"), os.path.join(directory, "y"), "--tau", "0.5"], "no gas frame")):
            code, message = exit_and_error(main, arguments)
            if code != 2 or needle not in message:
                checks.fail(f"{name}: exit {code}, stderr {message.strip()!r}")
    rows = [{"eruption": str(n), "class": c, **dict(zip(FEATURES, map(str, f)))} for n, c, f in (
        (0, "P2", (0.1, 0.9, 0.0, 0.5, 0.0, 0.2)), (1, "P2", (0.2, 0.8, 0.1, 0.6, 0.1, 0.3)),
        (2, "P2", (0.35, 0.6, 0.2, 0.7, 0.3, 0.5)), (3, "P5", (0.9, 0.0, 0.9, 0.6, 0.0, 0.1)))]
    check("typical eruptions", [row["eruption"] for row in typical_eruptions(rows, "table")] == ["1", "3"], True, 0)
    # The median row of P2 not finished: of the two finished ones, equally near their own median, the earlier.
    rows[1]["window_complete"] = "0"
    check("typical eruptions, finished windows first",
          [row["eruption"] for row in typical_eruptions(rows, "table")] == ["0", "3"], True, 0)
    return checks.report()


def main(argv):
    return run_command(COMMAND, parse, run, argv)
