#!/usr/bin/env python3
# The samples of a real-data study (docs/real-data.md) grouped by pose variant
# (corrected, odometry, corrected-n<severity>, ...): runs, samples, mean Error
# (and its mean at sample 0 and 9), the share of samples with Error >= 300 and
# >= THRESHOLD (give the run's k-means threshold from summary.md), and
# Gambino at threshold 2.0's mean suspect cells. Python 3, standard library.
#   tools/scripts/study_variants.py results/csail_odometry/samples.csv 386.4
import csv, collections, statistics, sys, re
rows = collections.defaultdict(list)
for r in csv.DictReader(open(sys.argv[1])):
    if r['indicator'] == 'gambino' and r['point'] == 'threshold=2' and r['score'] == 'mean_suspect':
        m = re.search(r'-(corrected|odometry|log)(-n[0-9.]+)?-', r['run'])
        rows[m.group(1) + (m.group(2) or '')].append(r)
th=float(sys.argv[2])
print(f'| variant | runs | samples | mean Error (sample 0 → 9) | Error ≥ 300 | Error ≥ {th} (k-means) | Gambino 2.0 suspect cells (sample 0 → 9) |')
print('|---|---|---|---|---|---|---|')
for k in sorted(rows):
    v = rows[k]
    e = [float(r['error']) for r in v]
    e0 = statistics.mean(float(r['error']) for r in v if r['sample'] == '0')
    e9 = statistics.mean(float(r['error']) for r in v if r['sample'] == '9')
    s0 = statistics.mean(int(r['suspect_cells']) for r in v if r['sample'] == '0')
    s9 = statistics.mean(int(r['suspect_cells']) for r in v if r['sample'] == '9')
    print(f"| {k} | {len(set(r['run'] for r in v))} | {len(v)} | {statistics.mean(e):.0f} ({e0:.0f} → {e9:.0f}) | {100*sum(x >= 300 for x in e)/len(e):.0f} % | {100*sum(x >= th for x in e)/len(e):.0f} % | {statistics.mean(int(r['suspect_cells']) for r in v):.0f} ({s0:.0f} → {s9:.0f}) |")
