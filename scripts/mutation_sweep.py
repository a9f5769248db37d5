#!/usr/bin/env python3
"""Runs mutated inputs through obscal_calibrate and obscal_degeneracy and counts the exit codes.

Usage: scripts/mutation_sweep.py [--bin build/bin] [--runs 10000] [--seed 11] [--jobs 2] [--work DIR]

Seeds are written by obscal_simulate (TUM local/global poses, a bag) and derived from them
(EuRoC CSV, hand-eye CSV, positions, a YAML config). Each run takes one seed, applies 1-4 random
mutations (byte flips, inserted/deleted bytes, duplicated/swapped/truncated lines, extreme numbers,
control bytes, invalid UTF-8), and runs a tool on it under a 4 GiB address-space limit and a 60 s
timeout. Prints the counts by tool and exit code; a run ended by a signal or the timeout is listed
with the file that caused it (kept under DIR/failures). Exit status 1 if any run crashed or timed out.
"""
import argparse
import collections
import concurrent.futures
import os
import random
import resource
import shutil
import subprocess
import sys
import tempfile

MEMORY_LIMIT = 4 << 30
TIMEOUT_S = 60
EXTREMES = [b"-1.2e306", b"1e308", b"nan", b"inf", b"-inf", b"9223372036854775807", b"-9223372036854775808",
            b"1.0", b"0", b"9.2e9", b"-9e9", b"1e-320", b"18446744073709551616", b"", b"\x7f", b"\xff\xfe", b"\xef\xbb\xbf"]


def limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def make_seeds(bin_dir, work):
    seeds = os.path.join(work, "seeds")
    os.makedirs(seeds, exist_ok=True)
    subprocess.run([os.path.join(bin_dir, "obscal_simulate"), "--write-tum", "--write-bag", "--duration", "6", "--local-rate", "50",
                    "--global-rate", "10", "--gps-rate", "5", "--imu-rate", "50", "-o", seeds],
                   check=True, stdout=subprocess.DEVNULL)
    local = open(os.path.join(seeds, "local_poses.tum")).read().splitlines()
    glob = open(os.path.join(seeds, "global_poses.tum")).read().splitlines()
    with open(os.path.join(seeds, "global.csv"), "w") as f:  # EuRoC: t[ns],px,py,pz,qw,qx,qy,qz
        f.write("#timestamp [ns],p_x,p_y,p_z,q_w,q_x,q_y,q_z\n")
        for line in glob:
            t, x, y, z, qx, qy, qz, qw = line.split()
            sec, _, frac = t.partition(".")
            f.write("%s%s,%s,%s,%s,%s,%s,%s,%s\n" % (sec, (frac + "000000000")[:9], x, y, z, qw, qx, qy, qz))
    with open(os.path.join(seeds, "local_hand_eye.csv"), "w") as f:
        for line in local:
            f.write(",".join(line.split()) + "\n")
    with open(os.path.join(seeds, "positions.txt"), "w") as f:
        for line in glob:
            f.write(" ".join(line.split()[:4]) + "\n")
    with open(os.path.join(seeds, "config.yaml"), "w") as f:
        f.write("local: %s\nglobal: %s\ntime-offset-search: [-1.5, 2.5]\nlocal-rotation-noise: 0.003\njson: true\n"
                % (os.path.join(seeds, "local_poses.tum"), os.path.join(seeds, "global_poses.tum")))
    return seeds


def mutate(data, rng):
    data = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        kind = rng.randrange(9)
        if not data:
            data = bytearray(b"\x00")
        p = rng.randrange(len(data))
        if kind == 0:
            data[p] ^= 1 << rng.randrange(8)
        elif kind == 1:
            data[p] = rng.randrange(256)
        elif kind == 2:
            data[p:p] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
        elif kind == 3:
            del data[p:p + rng.randint(1, 64)]
        elif kind == 4:  # 4 bytes of a little-endian length set to something large
            data[p:p + 4] = rng.choice([0xffffffff, 0x7fffffff, 0x00ffffff, 0, len(data)]).to_bytes(4, "little")
        elif kind == 5:  # a number replaced by an extreme value
            lines = bytes(data).split(b"\n")
            k = rng.randrange(len(lines))
            fields = lines[k].replace(b",", b" ").split()
            if fields:
                j = rng.randrange(len(fields))
                lines[k] = lines[k].replace(fields[j], rng.choice(EXTREMES), 1)
            data = bytearray(b"\n".join(lines))
        elif kind == 6:  # lines duplicated or swapped
            lines = bytes(data).split(b"\n")
            a, b = rng.randrange(len(lines)), rng.randrange(len(lines))
            if rng.random() < 0.5:
                lines.insert(a, lines[b])
            else:
                lines[a], lines[b] = lines[b], lines[a]
            data = bytearray(b"\n".join(lines))
        elif kind == 7:
            del data[rng.randrange(len(data)):]
        else:
            data[p:p] = rng.choice(EXTREMES)
    return bytes(data)


def cases(seeds):
    s = lambda name: os.path.join(seeds, name)
    return [
        ("calibrate-tum", "local_poses.tum", ["obscal_calibrate", "--local", "{m}", "--global", s("global_poses.tum")]),
        ("calibrate-tum-global", "global_poses.tum", ["obscal_calibrate", "--local", s("local_poses.tum"), "--global", "{m}"]),
        ("calibrate-euroc", "global.csv", ["obscal_calibrate", "--local", s("local_poses.tum"), "--global", "{m}", "--json"]),
        ("calibrate-hand-eye", "local_hand_eye.csv", ["obscal_calibrate", "--local", "{m}", "--global", s("global_poses.tum"), "--skip-invalid"]),
        ("calibrate-position", "positions.txt", ["obscal_calibrate", "--local", s("local_poses.tum"), "--global-position", "{m}"]),
        ("calibrate-config", "config.yaml", ["obscal_calibrate", "--config", "{m}"]),
        ("calibrate-bag", "simulation.bag", ["obscal_calibrate", "--bag", "{m}", "--local-topic", "/odom", "--global-topic", "/global/pose"]),
        ("calibrate-bag-gps", "simulation.bag", ["obscal_calibrate", "--bag", "{m}", "--local-topic", "/odom", "--global-topic", "/gps/fix", "--json"]),
        ("degeneracy-tum", "local_poses.tum", ["obscal_degeneracy", "--trajectory", "{m}", "--json"]),
        ("degeneracy-bag", "simulation.bag", ["obscal_degeneracy", "--bag", "{m}", "--topic", "/odom"]),
    ]


def run_one(args):
    index, seed, bin_dir, seeds, work, case = args
    name, source, command = case
    rng = random.Random(seed * 1000003 + index)
    data = mutate(open(os.path.join(seeds, source), "rb").read(), rng)
    run_dir = os.path.join(work, "run%d" % (index % 64))
    os.makedirs(run_dir, exist_ok=True)
    mutated = os.path.join(run_dir, "input" + os.path.splitext(source)[1])
    with open(mutated, "wb") as f:
        f.write(data)
    argv = [os.path.join(bin_dir, command[0])] + [a.replace("{m}", mutated) for a in command[1:]]
    if command[0] == "obscal_calibrate":
        argv += ["-q", "-o", os.path.join(run_dir, "result.yaml"), "--no-consistency-check"]
    try:
        done = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=TIMEOUT_S,
                              preexec_fn=limit_memory, cwd=run_dir)
        code = done.returncode
        outcome = "exit %d" % code if code >= 0 else "signal %d" % -code
    except subprocess.TimeoutExpired:
        outcome = "timeout"
    if outcome.startswith("signal") or outcome == "timeout":
        keep = os.path.join(work, "failures", "%s-%d%s" % (name, index, os.path.splitext(source)[1]))
        os.makedirs(os.path.dirname(keep), exist_ok=True)
        shutil.copy(mutated, keep)
        return name, outcome, keep
    return name, outcome, None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", default=os.path.join(os.path.dirname(__file__), "..", "build", "bin"))
    parser.add_argument("--runs", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--work", default=None)
    a = parser.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="obscal_mutation_")
    seeds = make_seeds(os.path.abspath(a.bin), work)
    all_cases = cases(seeds)
    jobs = [(k, a.seed, os.path.abspath(a.bin), seeds, work, all_cases[k % len(all_cases)]) for k in range(a.runs)]
    counts = collections.Counter()
    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for name, outcome, keep in pool.map(run_one, jobs):
            counts[(name, outcome)] += 1
            if keep:
                failures.append((name, outcome, keep))
    totals = collections.Counter()
    print("%-22s %-10s %7s" % ("case", "outcome", "runs"))
    for (name, outcome), n in sorted(counts.items()):
        print("%-22s %-10s %7d" % (name, outcome, n))
        totals[outcome] += n
    print("total: %d runs; %s" % (sum(totals.values()), ", ".join("%s: %d" % kv for kv in sorted(totals.items()))))
    for name, outcome, keep in failures:
        print("FAILURE %s %s %s" % (name, outcome, keep))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
