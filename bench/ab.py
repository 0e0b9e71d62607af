#!/usr/bin/env python3
"""Alternate two halo-bench binaries and compare their Table 1 rows.

The machines we measure on drift by 10-30% within minutes, so a change is timed against the
binary before it in one run: A, B, A, B, ... (bench/README.md, "Method"). Each round runs
`BINARY table1 ARGS` once per binary; the summary gives, per row, the median of the rounds'
medians and the least of their minima, and B's change against A.

    cp build/bench/halo-bench /tmp/halo-bench-before   # before the change
    ... change, build ...
    python3 bench/ab.py --rounds 4 /tmp/halo-bench-before build/bench/halo-bench -- \\
        --dataset demo,cthead --size 512 --steps 2 --M 4 --halos 1,4 --rows halo

Exit codes: 0, 2 usage, 4 a run failed (its output is printed).
"""
import argparse
import re
import resource
import statistics
import subprocess
import sys

# A Table 1 row: dataset, config, M, halos, ..., median ms, (min - max).
ROW = re.compile(r'^(\S+)\s+(reference\S*|halo\S*|whole\S*|preview\S*)\s+(\S+)\s+(\S+)\s+.*?\s(\d+\.\d+)\s+\((\d+) - (\d+)\)')


# A row's CPU time a frame (median, the process's, all threads), where table1 prints it.
CPU_ROW = re.compile(r'^cpu-ms (\S+) (\S+) (\S+) (\S+) (\d+\.\d+)$')


def rows(text):
    """The rows of one run's table as {(dataset, config, M, halos): (median, min, cpu ms or None)}."""
    found, cpu = {}, {}
    for line in text.splitlines():
        m = ROW.match(line)
        if m:
            found[m.group(1, 2, 3, 4)] = (float(m.group(5)), float(m.group(6)))
        c = CPU_ROW.match(line)
        if c:
            cpu[c.group(1, 2, 3, 4)] = float(c.group(5))
    return {k: v + (cpu.get(k),) for k, v in found.items()}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('a', help='the binary before the change')
    p.add_argument('b', help='the binary after it')
    p.add_argument('--rounds', type=int, default=4, help='A, B pairs (default 4)')
    argv = sys.argv[1:]
    cut = argv.index('--') if '--' in argv else len(argv)
    o = p.parse_args(argv[:cut])  # after --: the table1 options
    args = argv[cut + 1:]
    if o.rounds < 1:
        p.error('--rounds must be at least 1')
    runs = {'A': [], 'B': []}
    cpu = {'A': [], 'B': []}  # each run's CPU seconds (user + system, the whole process)
    for r in range(o.rounds):
        for name, binary in (('A', o.a), ('B', o.b)):
            print(f'round {r + 1}/{o.rounds}: {name} ({binary})', file=sys.stderr, flush=True)
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            try:
                done = subprocess.run([binary, 'table1', *args], capture_output=True, text=True)
            except OSError as e:
                print(f'{binary}: cannot run it: {e}', file=sys.stderr)
                return 4
            if done.returncode != 0:
                print(done.stdout + done.stderr, file=sys.stderr)
                print(f'{binary} table1 exited with {done.returncode}', file=sys.stderr)
                return 4
            runs[name].append(rows(done.stdout))
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu[name].append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
    keys = [k for k in runs['A'][0] if all(k in run for side in runs.values() for run in side)]
    if not keys:
        print('no Table 1 rows in the output of both binaries', file=sys.stderr)
        return 4
    print(f'{o.rounds} rounds, A = {o.a}, B = {o.b}; ms: median of the medians / least minimum')
    print(f'{"dataset":<9}{"config":<33}{"M":>3}{"halos":>6}{"A":>16}{"B":>16}{"change":>9}')
    for k in keys:
        med = {s: statistics.median(run[k][0] for run in runs[s]) for s in runs}
        low = {s: min(run[k][1] for run in runs[s]) for s in runs}
        change = 100.0 * (med['B'] - med['A']) / med['A'] if med['A'] > 0 else 0.0
        print(f'{k[0]:<9}{k[1]:<33}{k[2]:>3}{k[3]:>6}{med["A"]:>10.1f} /{low["A"]:>4.0f}'
              f'{med["B"]:>10.1f} /{low["B"]:>4.0f}{change:>+8.1f}%')
    cpu_keys = [k for k in keys if all(run[k][2] is not None for side in runs.values() for run in side)]
    if cpu_keys:  # table1 printed each row's CPU time a frame (binaries since issue 37's colour termination)
        print('CPU ms a frame (the process, all threads): median of the rounds\' medians')
        for k in cpu_keys:
            m = {s: statistics.median(run[k][2] for run in runs[s]) for s in runs}
            print(f'{k[0]:<9}{k[1]:<33}{k[2]:>3}{k[3]:>6}{m["A"]:>16.1f}{m["B"]:>16.1f}'
                  f'{100.0 * (m["B"] - m["A"]) / max(m["A"], 1e-9):>+8.1f}%')
    # The whole run's CPU time (loading and warm-up included, the same in both): less noisy
    # than wall time on a loaded machine, where a waiting thread costs wall time only.
    c = {s: statistics.median(cpu[s]) for s in cpu}
    print(f'CPU s a run (median of {o.rounds}): A {c["A"]:.1f}, B {c["B"]:.1f}, '
          f'change {100.0 * (c["B"] - c["A"]) / max(c["A"], 1e-9):+.1f}%')
    return 0


if __name__ == '__main__':
    sys.exit(main())
