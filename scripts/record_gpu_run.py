#!/usr/bin/env python3
"""Copies a device run (scripts/device_run.sh output) into results/gpu/, stamping the card and
commit into each file, and writes a Markdown summary of the tests and timings.

usage: scripts/record_gpu_run.py RUN_DIR COMMIT [--label NAME]
RUN_DIR holds gpu.txt, *_device_tests.json (gtest) and bench.json (Google Benchmark)."""
import json, pathlib, sys, argparse

ap = argparse.ArgumentParser()
ap.add_argument('run_dir'); ap.add_argument('commit'); ap.add_argument('--label', default='')
a = ap.parse_args()
run = pathlib.Path(a.run_dir)
out = pathlib.Path(__file__).resolve().parent.parent / 'results' / 'gpu'
out.mkdir(parents=True, exist_ok=True)
card = (run / 'gpu.txt').read_text().strip() if (run / 'gpu.txt').exists() else 'unknown'
tag = a.label or a.commit
lines = [f'# GPU run {tag}', '', f'- card: {card}', f'- commit: {a.commit}', '']

tests = []
for f in sorted(run.glob('*_device_tests.json')):
    j = json.loads(f.read_text())
    n, fails, skips = j.get('tests', 0), j.get('failures', 0), 0
    failed = []
    for s in j.get('testsuites', []):
        for t in s.get('testsuite', []):
            if t.get('result') == 'SKIPPED' or t.get('status') == 'NOTRUN': skips += 1
            if t.get('failures'): failed.append(s['name'] + '.' + t['name'])
    tests.append((f.stem, n, fails, skips, failed))
if tests:
    lines += ['| test executable | tests | failed | skipped |', '|---|---|---|---|']
    lines += [f'| {n} | {c} | {fl} | {sk} |' for n, c, fl, sk, _ in tests]
    for n, _, _, _, failed in tests:
        for t in failed: lines.append(f'- FAILED {n}: {t}')
    lines.append('')

bench = run / 'bench.json'
if bench.exists():
    j = json.loads(bench.read_text())
    j.setdefault('context', {})['gpu'] = card
    j['context']['tele3d_commit'] = a.commit
    # Google Benchmark writes NaN for the spread of a constant counter: not JSON, so null.
    nan_to_null = lambda v: None if isinstance(v, float) and v != v else v
    for b in j.get('benchmarks', []):
        for k in list(b):
            b[k] = nan_to_null(b[k])
    (out / f'bench-{tag}.json').write_text(json.dumps(j, indent=1, allow_nan=False))
    reps = max([b.get('repetitions', 1) for b in j.get('benchmarks', [])] or [1])
    lines += [f'| benchmark (median of {reps}) | real time ms |', '|---|---|']
    for b in j.get('benchmarks', []):
        if b.get('aggregate_name') == 'median':
            lines.append(f"| {b['run_name']} | {b['real_time']:.4f} |")
logs = out / f'logs-{tag}'
logs.mkdir(exist_ok=True)
for f in sorted(run.glob('*_device_tests.log')):
    (logs / f.name).write_text(f.read_text())
(out / f'run-{tag}.md').write_text('\n'.join(lines) + '\n')
print('\n'.join(lines))
