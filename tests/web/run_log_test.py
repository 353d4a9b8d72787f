#!/usr/bin/env python3
"""The mission log a real `rampart run` writes (CTest: web.run_log).

    run_log_test.py RAMPART_BIN SOURCE_DIR WORK_DIR

Experiment II (seed 1): the log validates against docs/mission-log.schema.json; every timeline sample
has the robot's modules in its configuration (moving between the two layouts during a reconfiguration);
at the end the bridge's pieces are placed, in the structure; a sample follows every controller_state event with that
state; the structure phases assembled, placed and crossed come in that order after the decision; the
goal_zone object is there; the world confirms the verdict (verdict.world_check) and the last true pose
is in the goal zone. Experiment I's drawers (tests/web/data/open-drawer.yaml): the world confirms the
drawer truly open.

A mission the world contradicts (tests/web/data/drift-off-the-zone.yaml: wheel slip unseen by
odometry): among seeds 1..3, every run the planner declared completed while the robot is truly outside
the zone is exit 1, verdict failed, category perception, with the world's measurement in the reason and
in verdict.world_check; at least one such run exists; `rampart batch` over the same seeds lists
exactly those as perception failures the world contradicts. Standard library and python3-jsonschema only.
"""
import json
import math
import pathlib
import re
import shutil
import subprocess
import sys

import jsonschema

rampart, source, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
schema = json.loads((source / 'docs/mission-log.schema.json').read_text())
failures = []


def check(cond, what, detail=''):
    print(('ok   ' if cond else 'FAIL ') + what + ('' if cond else f': {detail}'))
    if not cond:
        failures.append(what)


def run(scenario, seed, out):
    p = subprocess.run([rampart, 'run', str(source / scenario), '--seed', str(seed), '--out', str(out),
                        '--quiet'], capture_output=True, text=True, timeout=300)
    log = json.loads((out / 'mission.json').read_text()) if (out / 'mission.json').exists() else None
    return p, log


def inside(pose, zone):
    gx, gy, gz, _, _, yaw = zone['pose']
    dx, dy = pose[0] - gx, pose[1] - gy
    u = math.cos(yaw) * dx + math.sin(yaw) * dy
    v = -math.sin(yaw) * dx + math.cos(yaw) * dy
    return abs(u) <= zone['size_m'][0] / 2 and abs(v) <= zone['size_m'][1] / 2 and abs(pose[2] - gz) < 0.03


# --- Experiment II, seed 1 ------------------------------------------------------------------------
p, log = run('data/scenarios/experiment2.yaml', 1, work / 'exp2')
check(p.returncode == 0 and log is not None, 'experiment2 seed 1 completes and writes mission.json',
      p.stdout[-500:] + p.stderr[-500:])
if log is None:
    sys.exit(1)
try:
    jsonschema.validate(log, schema)
    check(True, 'the log validates against the schema')
except jsonschema.ValidationError as e:
    check(False, 'the log validates against the schema', f'{list(e.absolute_path)}: {e.message}')

configs = {c['name']: c for c in log['robot']['configurations']}
module_ids = [m['id'] for m in log['robot']['modules']]


def in_body(pose, body):
    """A module's centre in the body frame (the log's body poses are level: yaw only)."""
    dx, dy, dz = pose[0] - body[0], pose[1] - body[1], pose[2] - body[2]
    c, s_ = math.cos(body[5]), math.sin(body[5])
    return [c * dx + s_ * dy, -s_ * dx + c * dy, dz]


bad = []
moving = 0
for i, s in enumerate(log['timeline']):
    names = s['configuration'].split('->')
    cfgs = [configs.get(n) for n in names]
    ids = [m['id'] for m in s['modules']]
    if None in cfgs or ids != [m['module'] for m in cfgs[0]['modules']] or sorted(ids) != sorted(module_ids):
        bad.append(f'timeline[{i}] ({s["configuration"]}): modules {ids}')
        continue
    # each module at its offset in the body frame; during a reconfiguration A->B between its two offsets
    for m, a, b in zip(s['modules'], cfgs[0]['modules'], cfgs[-1]['modules']):
        p = in_body(m['pose'], s['pose'])
        lo = [min(u, v) - 1e-4 for u, v in zip(a['offset'][:3], b['offset'][:3])]
        hi = [max(u, v) + 1e-4 for u, v in zip(a['offset'][:3], b['offset'][:3])]
        if not all(l <= x <= h for l, x, h in zip(lo, p, hi)):
            bad.append(f'timeline[{i}] ({s["configuration"]}) {m["id"]} at {p} in the body frame, '
                       f'not at its offset {a["offset"][:3]}' + (f' or towards {b["offset"][:3]}' if len(cfgs) > 1 else ''))
    moving += len(cfgs) > 1
check(not bad and len(log['timeline']) > 100, 'every sample has the modules of its configuration', '; '.join(bad[:3]))
reconfigurations = [e for e in log['events'] if e['kind'] == 'reconfiguration' and e['status'] == 'started']
check(not reconfigurations or moving >= 10,
      'during a reconfiguration the samples show the modules moving between the two layouts',
      f'{len(reconfigurations)} reconfigurations, {moving} samples "A->B"')
structure = log['structures'][0] if log['structures'] else None
end_pieces = {p['id']: p for p in log['timeline'][-1]['pieces']}
check(structure is not None and all(end_pieces[q]['state'] == 'placed' and end_pieces[q].get('structure') == structure['id']
                                    for q in structure['pieces']),
      "at the end the structure's pieces are placed, in the structure", json.dumps(list(end_pieces.values()))[:300])

events = log['events']
states = [e for e in events if e['kind'] == 'controller_state']
check(len(states) >= 2, 'the log has controller_state events', len(states))
lagging = []
final_at = {}  # several changes at one instant: the last one is the state from then on
for e in states:
    final_at[(e['controller'], e['t_s'])] = e
for e in final_at.values():
    # what the viewer shows at the event's time: the last sample at or before it
    upto = [s for s in log['timeline'] if s['t_s'] <= e['t_s']]
    shown = next((c['state'] for c in upto[-1]['controllers'] if c['controller'] == e['controller']), None) if upto else None
    if shown != e['state']:
        lagging.append(f'{e["controller"]} -> {e["state"]} at {e["t_s"]:.2f} s, last sample by then: {shown}')
check(not lagging, 'the last sample at each controller_state event has the new state', '; '.join(lagging))
last = log['timeline'][-1]
check(abs(last['t_s'] - max(e['t_s'] for e in events)) < 1e-6,
      'the last sample is at the last event (no sample after the mission)', f'{last["t_s"]}')

kinds = [(e['kind'], e.get('phase')) for e in events]
order = [kinds.index(k) if k in kinds else -1 for k in
         [('structure_decision', None), ('structure', 'assembled'), ('structure', 'placed'), ('structure', 'crossed')]]
check(order[0] >= 0 and order == sorted(order) and len(set(order)) == 4,
      'structure decision, assembled, placed, crossed in that order', order)
zones = [o for o in log['world']['objects'] if o['kind'] == 'goal_zone']
check(len(zones) == 1, 'the log carries the goal_zone object', len(zones))
wc = log['verdict'].get('world_check')
check(wc is not None and wc['claimed'] == 'completed' and wc['confirmed'] and
      [c['what'] for c in wc['checks']] == ['robot_in_zone'] and wc['checks'][0]['holds'],
      'the world confirms the completed verdict (robot_in_zone holds)', json.dumps(wc))
check(bool(zones) and inside(last['pose'], zones[0]), 'the last true pose is in the goal zone', last['pose'])

# --- the drawer check: Experiment I's world, find the drawers and open the lowest ----------------------
p, log = run('tests/web/data/open-drawer.yaml', 1, work / 'open-drawer')
wc = log['verdict'].get('world_check') if log else None
check(p.returncode == 0 and wc is not None and wc['confirmed'] and
      [(c['what'], c['holds']) for c in wc['checks']] == [('drawer_open', True)] and
      re.match(r'drawer 1 is truly open 0\.2[0-9]+ m', wc['checks'][0]['detail']) is not None and
      wc['unchecked'] == ['pink_drawer (seen pink label)'],
      'the world confirms the drawer truly open (drawer_open holds; the label sighting is unchecked)',
      json.dumps(wc) + p.stdout[-300:])

# --- a "completed" the world contradicts ----------------------------------------------------------
drift = 'tests/web/data/drift-off-the-zone.yaml'
seeds = range(1, 4)
contradicted = []
for seed in seeds:
    p, log = run(drift, seed, work / f'drift-{seed}')
    if log is None:
        check(False, f'drift seed {seed} writes mission.json', p.stderr[-300:])
        continue
    v = log['verdict']
    wc = v.get('world_check')
    if wc is None:
        check(v['outcome'] != 'completed', f'drift seed {seed}: a completed verdict carries its world check', v)
        continue
    outside = [c for c in wc['checks'] if not c['holds']]
    if not outside:
        check(v['outcome'] == 'completed' and p.returncode == 0 and wc['confirmed'],
              f'drift seed {seed}: confirmed, so completed (exit 0)', f'{v} exit {p.returncode}')
        continue
    contradicted.append(seed)
    m = re.search(r'verdict: failed: the planner declared the mission completed .* but the world contradicts it: '
                  r'in_goal_zone \(inside pink zone\): the robot is truly at \(.*\), [0-9.]+ m outside goal', p.stdout)
    check(p.returncode == 1 and m is not None, f'drift seed {seed}: exit 1 and the reason names the world\'s measurement',
          f'exit {p.returncode}: {p.stdout[-400:]}')
    check(v['outcome'] == 'failed' and v['category'] == 'perception' and wc['claimed'] == 'completed'
          and not wc['confirmed'] and outside[0]['what'] == 'robot_in_zone',
          f'drift seed {seed}: logged as failed, perception, claimed completed, not confirmed', json.dumps(v))
    # the zone of the drift scenario's own world (its log), not Experiment II's read above
    drift_zones = [o for o in log['world']['objects'] if o['kind'] == 'goal_zone']
    check(len(drift_zones) == 1, f'drift seed {seed}: the log carries the goal_zone object', len(drift_zones))
    check(bool(drift_zones) and not inside(log['timeline'][-1]['pose'], drift_zones[0]),
          f'drift seed {seed}: the robot truly ends outside the zone',
          f"{log['timeline'][-1]['pose']} vs {drift_zones[0] if drift_zones else None}")
    try:
        jsonschema.validate(log, schema)
        check(True, f'drift seed {seed}: the log validates')
    except jsonschema.ValidationError as e:
        check(False, f'drift seed {seed}: the log validates', e.message)
check(len(contradicted) >= 1, 'some drift run is a completed the world contradicts', contradicted)

p = subprocess.run([rampart, 'batch', str(source / drift), '--runs', str(len(seeds)), '--seed', '1', '--jobs', '1'],
                   capture_output=True, text=True, timeout=600)
m = re.search(r'^perception\s+(\d+)', p.stdout, re.M)
listed = sorted(int(s) for s in re.findall(r'seed (\d+): perception: the planner declared the mission completed', p.stdout))
check(p.returncode == 0 and m is not None and int(m.group(1)) >= len(contradicted) and listed == contradicted,
      'rampart batch counts the contradicted runs (and only those) as world-contradicted perception failures',
      f'contradicted {contradicted}, batch: {p.stdout}')

print(f'{len(failures)} failed')
sys.exit(1 if failures else 0)
