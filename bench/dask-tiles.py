"""Tile-parallel speed-up of glint.dask on a local cluster.

Renders one scene on a LocalCluster of one worker process and of N worker
processes (one thread each), for several tile counts, alternating the
clusters round by round, and prints the median wall time of each
(submit to assembled image, scene read by the workers). Every image is
checked against a local render first.

    python bench/dask-tiles.py [SCENE] [--size 384] [--rounds 5] [--workers 2]

Needs the glint package and Dask in the interpreter that runs it
(pip install ./crates/glint-py 'dask[distributed]').
"""

import argparse
import statistics
import time

import numpy as np
from distributed import Client, LocalCluster

import glint
import glint.dask


def cluster(workers):
    c = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                     dashboard_address=None)
    return c, Client(c)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("scene", nargs="?", default="spd:balls")
    p.add_argument("--size", type=int, default=384)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--tiles", default="1,4,16,64,256")
    a = p.parse_args()
    options = dict(spd=a.scene.startswith("spd:"), width=a.size, height=a.size, threads=1)
    tile_counts = [int(t) for t in a.tiles.split(",")]
    local = glint.render(a.scene, **options)
    clusters = {n: cluster(n) for n in (1, a.workers)}
    times = {(n, t): [] for n in clusters for t in tile_counts}
    try:
        for n, (_, client) in clusters.items():  # warm: workers import glint
            assert np.array_equal(glint.dask.render(a.scene, client, tiles=4, **options), local)
        for _ in range(a.rounds):
            for t in tile_counts:
                for n, (_, client) in clusters.items():
                    start = time.perf_counter()
                    img = glint.dask.render(a.scene, client, tiles=t, **options)
                    times[(n, t)].append(time.perf_counter() - start)
                    assert np.array_equal(img, local), (n, t)
            for threads in (1, a.workers):
                start = time.perf_counter()
                glint.render(a.scene, **dict(options, threads=threads))
                times.setdefault(("local", threads), []).append(time.perf_counter() - start)
    finally:
        for c, client in clusters.values():
            client.close()
            c.close()
    print(f"{a.scene} at {a.size}x{a.size}, {a.rounds} rounds, medians (s)")
    print(f"| tiles | 1 worker | {a.workers} workers | speed-up |")
    print("| ---: | ---: | ---: | ---: |")
    for t in tile_counts:
        one = statistics.median(times[(1, t)])
        many = statistics.median(times[(a.workers, t)])
        print(f"| {t} | {one:.3f} | {many:.3f} | {one / many:.2f} |")
    for threads in (1, a.workers):
        m = statistics.median(times[("local", threads)])
        print(f"glint.render in this process, {threads} thread(s): {m:.3f} s")


if __name__ == "__main__":
    main()
