"""PLIF-like animation of a run: one frame per snapshot between two times (tracer mass fraction, gas
velocity, bubble outlines; analysis/plot_plif.py), written as PNG frames and, when Pillow is present
(Debian's python3-pil), as an animated GIF; as MP4 too when Debian's ffmpeg is installed.
Usage: animate_plif.py RUN_DIR OUT_DIR [FROM_S] [TO_S] [TRACER] [TOP_M]"""
import glob
import os
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from freeboard_h5 import read_gas, read_tracers
from plot_plif import draw


def snapshots_between(run_dir, start, stop):
    chosen = []
    for path in sorted(glob.glob(os.path.join(run_dir, "particles_*.h5"))):
        time = read_gas(path)["time"]
        if start - 1e-9 <= time <= stop + 1e-9:
            chosen.append(path)
    return chosen


def main(run_dir, out_dir, start=0.0, stop=1e4, tracer=None, top=None):
    os.makedirs(out_dir, exist_ok=True)
    frames = []
    for number, path in enumerate(snapshots_between(run_dir, start, stop)):
        gas = read_gas(path)
        tracers = read_tracers(path)
        name = tracer or next(iter(tracers))
        width = gas["cells"][0] * gas["spacing"][0]
        height = top if top is not None else gas["cells"][1] * gas["spacing"][1]
        figure, axes = plt.subplots(figsize=(5, 5 * height / width + 0.8))
        draw(axes, gas, tracers, name, stride=2, top=top)
        frame = os.path.join(out_dir, f"frame_{number:04d}.png")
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
        gif = os.path.join(out_dir, "plif.gif")
        images[0].save(gif + ".tmp.gif", save_all=True, append_images=images[1:], duration=150, loop=0)
        os.replace(gif + ".tmp.gif", gif)
        print(f"gif={gif}")
    except ImportError:
        print("gif=none (python3-pil not installed)")
    if shutil.which("ffmpeg"):
        mp4 = os.path.join(out_dir, "plif.mp4")
        os.system(f"ffmpeg -loglevel error -y -framerate 7 -i {out_dir}/frame_%04d.png -pix_fmt yuv420p "
                  f"-vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' {mp4}")
        print(f"mp4={mp4}")
    else:
        print("mp4=none (Debian's ffmpeg not installed)")


if __name__ == "__main__":
    arguments = sys.argv[1:]
    main(arguments[0], arguments[1], float(arguments[2]) if len(arguments) > 2 else 0.0,
         float(arguments[3]) if len(arguments) > 3 else 1e4, arguments[4] if len(arguments) > 4 else None,
         float(arguments[5]) if len(arguments) > 5 else None)
