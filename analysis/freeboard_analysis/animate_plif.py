"""PLIF-like animation of a run: one frame per snapshot between two times (tracer mass fraction, gas
velocity, bubble outlines, as plot-plif draws them), written as PNG frames and, when Pillow is present
(Debian's python3-pil), as an animated GIF; as MP4 too when Debian's ffmpeg is installed."""
import glob
import os
import shutil
import subprocess

from freeboard_analysis.command_line import new_parser, run_command
from freeboard_analysis.errors import InputError
from freeboard_analysis.freeboard_h5 import read_gas, read_gas_time, read_tracers
from freeboard_analysis.layers import add_layer_option
from freeboard_analysis.output import check_folder, pyplot
from freeboard_analysis.plot_plif import choose_tracer, draw

COMMAND = "animate-plif"
SUMMARY = "PLIF-like frames of a run between two times (PNG frames, GIF, MP4)"


def parse(argv):
    parser = new_parser(COMMAND, __doc__)
    parser.add_argument("run_dir", metavar="RUN_DIR", help="a run folder with snapshots particles_NNNNNN.h5")
    parser.add_argument("out_dir", metavar="OUT_DIR", help="folder for frame_NNNN.png and plif.gif (created)")
    parser.add_argument("start", metavar="FROM_S", type=float, nargs="?", default=0.0, help="first time [s] (default 0)")
    parser.add_argument("stop", metavar="TO_S", type=float, nargs="?", default=1e4, help="last time [s] (default: the end)")
    parser.add_argument("tracer", metavar="TRACER", nargs="?", help="tracer name (default: the first)")
    parser.add_argument("top", metavar="TOP_M", type=float, nargs="?", help="top of the picture [m] (default: the domain's)")
    add_layer_option(parser)
    return parser.parse_args(argv)


def snapshots_between(run_dir, start, stop):
    if not os.path.isdir(run_dir):
        raise InputError(f"{run_dir}: no such run folder")
    paths = sorted(glob.glob(os.path.join(run_dir, "particles_*.h5")))
    if not paths:
        raise InputError(f"{run_dir}: no snapshots (particles_NNNNNN.h5)")
    return [path for path in paths if start - 1e-9 <= read_gas_time(path) <= stop + 1e-9]


def run(options):
    plt = pyplot()
    check_folder(os.path.normpath(options.out_dir))
    snapshots = snapshots_between(options.run_dir, options.start, options.stop)
    os.makedirs(options.out_dir, exist_ok=True)
    frames = []
    for number, path in enumerate(snapshots):
        gas = read_gas(path)
        tracers = read_tracers(path)
        name = choose_tracer(tracers, options.tracer, path)
        top = options.top
        width = gas["cells"][0] * gas["spacing"][0]
        height = top if top is not None else gas["cells"][1] * gas["spacing"][1]
        figure, axes = plt.subplots(figsize=(5, 5 * height / width + 0.8))
        draw(axes, gas, tracers, name, stride=2, top=top, layer=options.layer, path=path)
        frame = os.path.join(options.out_dir, f"frame_{number:04d}.png")
        figure.savefig(frame + ".tmp.png", dpi=90)
        plt.close(figure)
        os.replace(frame + ".tmp.png", frame)
        frames.append(frame)
    print(f"frames={len(frames)}")
    if not frames:
        return
    try:
        from PIL import Image
        images = [Image.open(frame).convert("P", palette=Image.ADAPTIVE) for frame in frames]
        gif = os.path.join(options.out_dir, "plif.gif")
        images[0].save(gif + ".tmp.gif", save_all=True, append_images=images[1:], duration=150, loop=0)
        os.replace(gif + ".tmp.gif", gif)
        print(f"gif={gif}")
    except ImportError:
        print("gif=none (python3-pil not installed)")
    if shutil.which("ffmpeg"):
        mp4 = os.path.join(options.out_dir, "plif.mp4")
        subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-framerate", "7",
                        "-i", os.path.join(options.out_dir, "frame_%04d.png"), "-pix_fmt", "yuv420p",
                        "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", mp4], check=False)
        print(f"mp4={mp4}")
    else:
        print("mp4=none (Debian's ffmpeg not installed)")


def main(argv):
    return run_command(COMMAND, parse, run, argv)
