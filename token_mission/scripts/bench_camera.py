#!/usr/bin/env python3
"""Times the camera: model fit, render per frame and JPEG encode per frame.

Runs on a synthetic labyrinth of 25 wall pieces (100 segments) with tokens,
driving the robot around a circle so walls and tokens move through the view.
"""

import argparse
import os
import time
from collections import namedtuple

import numpy as np

from labyrinth_sim.camera_model import CameraModel
from labyrinth_sim.camera_render import CameraRenderer, encode_jpeg

GRID_CSV = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                        "token_detector", "config", "camera_grid_410x308.csv")

Token = namedtuple("Token", "name x y size yaw")


class BenchWorld(object):
    """Wall pieces 0.5 x 0.05 m on a 0.5 m lattice inside a 3 x 3 m square."""

    def __init__(self, seed=0):
        rng = np.random.default_rng(seed)
        boxes = [(1.5, -0.025, 3.0, 0.05), (1.5, 2.975, 3.0, 0.05),
                 (-0.025, 1.5, 0.05, 3.0), (2.975, 1.5, 0.05, 3.0)]
        while len(boxes) < 25:
            i, j = rng.integers(1, 6, 2)
            if rng.random() < 0.5:
                boxes.append((0.5 * i - 0.25, 0.5 * j, 0.5, 0.05))
            else:
                boxes.append((0.5 * i, 0.5 * j - 0.25, 0.05, 0.5))
        self.segments = np.array([edge for box in boxes
                                  for edge in self._box_edges(*box)])
        self.tokens = [Token(k, 0.25 + 0.5 * (k % 6), 0.25 + 0.5 * (k // 6),
                             0.10, 0.3 * k) for k in range(12)]
        self.wall_height = 0.20

    @staticmethod
    def _box_edges(cx, cy, width, height):
        x0, x1 = cx - width / 2.0, cx + width / 2.0
        y0, y1 = cy - height / 2.0, cy + height / 2.0
        return [(x0, y0, x1, y0), (x1, y0, x1, y1), (x1, y1, x0, y1),
                (x0, y1, x0, y0)]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--quality", type=int, default=80)
    parser.add_argument("--noise", action="store_true",
                        help="lighting variation and pixel noise on")
    args = parser.parse_args()

    start = time.perf_counter()
    camera = CameraModel.from_grid_csv(GRID_CSV)
    fitted = time.perf_counter()
    options = dict(lighting=1.0, noise_std=4.0) if args.noise else {}
    renderer = CameraRenderer(camera, **options)
    prepared = time.perf_counter()
    print("fit %.1f ms, renderer setup %.1f ms"
          % (1e3 * (fitted - start), 1e3 * (prepared - fitted)))
    roll, pitch, yaw = np.degrees(camera.rpy)
    print("f %.1f px, k1 %.3f, camera at (%.3f, %.3f, %.3f) m, roll %.1f, "
          "tilt %.1f, yaw %.1f deg" % ((camera.focal_px, camera.k1)
                                       + tuple(camera.position)
                                       + (roll, pitch, yaw)))

    world = BenchWorld()
    print("world: %d wall segments, %d tokens"
          % (len(world.segments), len(world.tokens)))
    angles = np.linspace(0.0, 2.0 * np.pi, args.frames)
    poses = [(1.5 + 0.7 * np.cos(a), 1.5 + 0.7 * np.sin(a), a + np.pi / 2.0)
             for a in angles]
    render_time = encode_time = 0.0
    size = 0
    for pose in poses:
        t0 = time.perf_counter()
        image = renderer.render(world, pose)
        t1 = time.perf_counter()
        size += len(encode_jpeg(image, args.quality))
        t2 = time.perf_counter()
        render_time += t1 - t0
        encode_time += t2 - t1
    print("render %.2f ms/frame, jpeg encode %.2f ms/frame (%.1f kB)"
          % (1e3 * render_time / len(poses), 1e3 * encode_time / len(poses),
             size / 1024.0 / len(poses)))


if __name__ == "__main__":
    main()
