"""The power spectral density of a probe trace (probe_points.csv of a run with [[point_probe]] entries) and
its dominant frequency: the bubbling frequency of a fluidised bed, read from the pressure at one point as
experimentalists read it from a pressure probe.

Welch's method on numpy alone: the trace of one point (--point, default the first in the file) and one
column (--column, default pressure_pa), within [--from, --to], is cut into segments of --segments
equal parts' length (half-overlapping: 2 N / (segments + 1) samples each), each segment's mean removed
and a periodic Hann window applied; the one-sided PSD is the mean of the segments' |FFT|^2 scaled by
1 / (f_s sum w^2), doubled except at 0 and the Nyquist frequency, so that its integral over frequency is
the variance of the trace. The samples must be evenly spaced in time (probes.interval, or every step).
The dominant frequency is the frequency of the largest PSD value above 0 Hz, refined by a parabola
through that bin and its two neighbours; the bin width is its resolution.
Writes OUT_PREFIX.csv (frequency_hz, psd_per_hz: the column's unit squared per Hz) and OUT_PREFIX.png,
prints key=value lines."""
import os
import tempfile

import numpy as np

from freeboard_analysis.checks import Checks, quietly
from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.csv_tables import csv_header
from freeboard_analysis.errors import InputError
from freeboard_analysis.output import pyplot, save_csv, save_figure

COMMAND = "pressure-spectrum"
SUMMARY = "power spectral density of a probe trace (Welch, Hann) and its dominant frequency (CSV, PNG)"
TIME_COLUMN = "time_s"
EVEN_SPACING = 1e-6  # relative spread of the sample spacing taken as even (times carry the clock's round-off)


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("probe_csv", metavar="PROBE_CSV", help="a probe table with time_s (probe_points.csv)")
    parser.add_argument("out_prefix", metavar="OUT_PREFIX", help="writes OUT_PREFIX.csv and OUT_PREFIX.png")
    parser.add_argument("--point", help="the point (column `point`) whose trace is analysed (default: the first)")
    parser.add_argument("--column", default="pressure_pa", help="the column analysed (default pressure_pa)")
    parser.add_argument("--segments", type=int, default=8,
                        help="Welch segments: half-overlapping, 2 N / (segments + 1) samples each (default 8)")
    parser.add_argument("--from", dest="start", type=float, default=-np.inf, help="window start [s] (default: all)")
    parser.add_argument("--to", dest="stop", type=float, default=np.inf, help="window end [s] (default: all)")
    return parser.parse_args(argv)


def read_trace(path, column, point=None, start=-np.inf, stop=np.inf):
    """(times [s], values, point name or None) of one point's `column` in the probe table at `path`."""
    header = csv_header(path, (TIME_COLUMN, column), "a probe table such as probe_points.csv")
    table = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8"))
    if "point" in header:
        points = list(dict.fromkeys(str(name) for name in table["point"]))
        if not points:
            raise InputError(f"{path}: no rows")
        point = points[0] if point is None else point
        if point not in points:
            raise InputError(f"{path}: no point '{point}' (the file has: {', '.join(points)})")
        table = table[table["point"] == point]
    elif point is not None:
        raise InputError(f"{path}: no column point, so --point {point} names nothing")
    times = np.asarray(table[TIME_COLUMN], dtype=float)
    values = np.asarray(table[column], dtype=float)
    inside = (times >= start) & (times <= stop)
    return times[inside], values[inside], point


def sampling_frequency(times, source):
    """1 / the sample spacing [Hz]; an InputError when the samples are too few or unevenly spaced."""
    if len(times) < 4:
        raise InputError(f"{source}: {len(times)} samples, a spectrum needs at least 4")
    spacing = np.diff(times)
    mean = float(np.mean(spacing))
    if not mean > 0 or np.max(np.abs(spacing - mean)) > EVEN_SPACING * mean:
        raise InputError(f"{source}: the samples are not evenly spaced in time (spacing {spacing.min():.6g} to "
                         f"{spacing.max():.6g} s)")
    return 1.0 / mean


def welch(values, frequency, segments):
    """(frequencies [Hz], one-sided PSD [unit^2/Hz]) by Welch's method as the module text says."""
    n = len(values)
    length = max(4, min(n, int(2 * n // (segments + 1))))
    step = max(1, length // 2)
    window = 0.5 - 0.5 * np.cos(2.0 * np.pi * np.arange(length) / length)  # periodic Hann
    scale = 1.0 / (frequency * np.sum(window ** 2))
    spectra = []
    for begin in range(0, n - length + 1, step):
        piece = values[begin:begin + length]
        spectra.append(np.abs(np.fft.rfft(window * (piece - piece.mean()))) ** 2 * scale)
    density = np.mean(spectra, axis=0)
    density[1:length // 2 + (length % 2)] *= 2.0  # one-sided: every bin but 0 and the Nyquist bin
    return np.fft.rfftfreq(length, 1.0 / frequency), density


def dominant_frequency(frequencies, density):
    """The frequency of the largest PSD above 0 Hz, refined by a parabola through its neighbours [Hz]."""
    k = 1 + int(np.argmax(density[1:]))
    if 1 < k < len(density) - 1:
        low, peak, high = density[k - 1], density[k], density[k + 1]
        curvature = low - 2.0 * peak + high
        shift = 0.5 * (low - high) / curvature if curvature < 0 else 0.0
        return frequencies[k] + shift * (frequencies[1] - frequencies[0])
    return frequencies[k]


def spectrum(path, column="pressure_pa", point=None, segments=8, start=-np.inf, stop=np.inf):
    times, values, point = read_trace(path, column, point, start, stop)
    source = path + (f" (point {point})" if point else "")
    frequency = sampling_frequency(times, source)
    frequencies, density = welch(values, frequency, segments)
    return {"point": point, "frequencies": frequencies, "density": density, "sampling_frequency": frequency,
            "samples": len(values), "dominant": dominant_frequency(frequencies, density),
            "variance": float(np.var(values))}


def run(options):
    if options.segments < 1:
        raise InputError(f"--segments {options.segments}: at least 1")
    result = spectrum(options.probe_csv, options.column, options.point, options.segments, options.start, options.stop)
    frequencies, density = result["frequencies"], result["density"]
    save_csv(options.out_prefix + ".csv", np.column_stack([frequencies, density]), "frequency_hz,psd_per_hz")
    plt = pyplot()
    figure, axes = plt.subplots(figsize=(6, 4))
    axes.semilogy(frequencies[1:], density[1:])
    axes.axvline(result["dominant"], color="grey", linestyle="--", label=f"{result['dominant']:.3f} Hz")
    axes.set_xlabel("frequency [Hz]")
    axes.set_ylabel(f"PSD of {options.column} [per Hz]")
    axes.legend()
    save_figure(figure, options.out_prefix + ".png")
    if result["point"]:
        print(f"point={result['point']}")
    print(f"column={options.column}\nsamples={result['samples']}\nsampling_frequency_hz={result['sampling_frequency']:.6g}")
    print(f"resolution_hz={frequencies[1] - frequencies[0]:.6g}\ndominant_frequency_hz={result['dominant']:.6g}")


def self_test():
    """A made-up probe table of two points sampled at 500 Hz for 20 s: `bed` a 3.7 Hz sine of amplitude
    100 Pa on 101325 Pa with white noise of 20 Pa, `freeboard` a 11 Hz sine. The dominant frequency of
    `bed` must be 3.7 Hz within a tenth of the resolution (the refined peak), that of `freeboard` 11 Hz,
    and the integral of the PSD the variance of the trace within 1 % (Welch's scaling: 5000 + 400 Pa^2)."""
    checks = Checks()
    rate, duration = 500.0, 20.0
    times = np.arange(int(rate * duration)) / rate
    noise = np.random.default_rng(7).normal(0.0, 20.0, len(times))
    bed = 101325.0 + 100.0 * np.sin(2.0 * np.pi * 3.7 * times) + noise
    freeboard = 101300.0 + 5.0 * np.sin(2.0 * np.pi * 11.0 * times)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "probe_points.csv")
        with open(path, "w") as table:
            table.write("time_s,step,point,cell_i,cell_j,cell_k,pressure_pa,gas_velocity_x_m_per_s,"
                        "gas_velocity_y_m_per_s,gas_velocity_z_m_per_s,void_fraction\n")
            for step, time in enumerate(times):
                table.write(f"{time:.17g},{step},bed,3,4,0,{bed[step]:.17g},0,0.1,0,0.5\n")
                table.write(f"{time:.17g},{step},freeboard,3,12,0,{freeboard[step]:.17g},0,0.4,0,1\n")
        first = spectrum(path)
        second = spectrum(path, point="freeboard")
        resolution = first["frequencies"][1] - first["frequencies"][0]
        checks.near("bed dominant_frequency_hz", first["dominant"], 3.7, 0.1 * resolution / 3.7)
        checks.near("freeboard dominant_frequency_hz", second["dominant"], 11.0, 0.1 * resolution / 11.0)
        if first["point"] != "bed":
            checks.fail(f"default point = {first['point']}, expected the first, bed")
        integral = float(np.sum(first["density"]) * resolution)
        checks.near("integral of the PSD [Pa^2]", integral, first["variance"], 0.01)
        checks.near("sampling_frequency_hz", first["sampling_frequency"], rate, 1e-9)
        out = os.path.join(folder, "spectrum")
        quietly(run, parse([path, out, "--point", "bed"]))
        written = np.loadtxt(out + ".csv", delimiter=",", skiprows=1)
        checks.near("rows of OUT.csv", len(written), len(first["frequencies"]), 0)
    return checks.report()


def main(argv):
    return run_command(COMMAND, parse, run, argv)
