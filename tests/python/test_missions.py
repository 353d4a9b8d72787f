"""rampart.run and rampart.batch: the mission log as a dict, the batch table of `rampart batch`,
Ctrl-C."""

import json
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import rampart

EXPERIMENT1 = "data/scenarios/experiment1.yaml"
NO_BUILD = "data/scenarios/no-build.yaml"  # the shortest scenario


def test_run_experiment1_seed1_gives_the_cli_verdict_and_writes_the_same_log(source, cli, tmp_path):
    log = rampart.run(source / EXPERIMENT1, 1, out=tmp_path / "run")
    assert log["format"] == "rampart-mission"
    assert log["mission"]["seed"] == 1
    # `rampart run --quiet` prints "verdict: <outcome>: <reason> (<t> s simulated)"
    text = cli("run", EXPERIMENT1, "--seed", 1, "--quiet", expect=0)
    verdict = text.strip().splitlines()[-1]
    outcome = {"completed": "completed", "cannot_complete": "cannot_complete", "failed": "failed"}
    assert verdict.startswith(f"verdict: {outcome[log['verdict']['outcome']]}: ")
    assert log["verdict"]["reason"] in verdict
    assert log["verdict"]["outcome"] == "completed"
    # the dict is the JSON of mission.json
    with open(tmp_path / "run" / "mission.json") as f:
        assert json.load(f) == log
    assert (tmp_path / "run" / "moments.png").is_file()


def test_run_without_recovery_and_faults_is_deterministic(source):
    a = rampart.run(source / NO_BUILD, 3, recovery=False, fault_scale=0)
    b = rampart.run(str(source / NO_BUILD), 3, recovery=False, fault_scale=0)
    assert a["verdict"] == b["verdict"] and len(a["events"]) == len(b["events"])


def test_batch_gives_the_table_of_rampart_batch(source, cli):
    t = rampart.batch(source / NO_BUILD, runs=3, seed=1, jobs=2)
    assert t["table"] == cli("batch", NO_BUILD, "--runs", 3, "--seed", 1, "--jobs", 2)
    assert [o["seed"] for o in t["outcomes"]] == [1, 2, 3]
    assert sum(t["counts"].values()) == 3
    assert [f["seed"] for f in t["failures"]] == [o["seed"] for o in t["outcomes"]
                                                  if o["category"] != "success"]



def test_batch_over_generated_worlds_holds_the_json_of_rampart_batch(source, cli, tmp_path):
    worlds = tmp_path / "worlds"
    t = rampart.batch(generate="gap", runs=2, seed=3, jobs=2, fault_scale=0, recovery=False,
                      worlds=worlds)
    # the CLI on the same worlds (the same draws, written to the same files) and seeds
    out = tmp_path / "cli.json"
    stdout = cli("batch", "--generate", "gap", "--runs", 2, "--seed", 3, "--jobs", 2,
                 "--fault-scale", 0, "--no-recovery", "--worlds", worlds, "--json", out)
    j = json.loads(out.read_text())
    assert t["table"] == stdout == j["table"]
    assert t["outcomes"] == j["outcomes"]
    # the runs by ending code, as the CLI groups them: every run counted once
    assert t["codes"] == j["codes"]
    assert sum(r["runs"] for r in t["codes"]) == 2
    assert all(o["code"] for o in t["outcomes"])
    for key in ("generate", "worlds", "runs", "first_seed", "fault_scale", "recovery",
                "worlds_summary"):
        assert t[key] == j[key], key
    assert "scenario" not in t
    assert t["counts"] == {k: v["runs"] for k, v in j["counts"].items()}
    assert t["judgements"] == {k: v["runs"] for k, v in j["judgements"].items()}
    # each run names its world's file, which states the answer the run is judged against
    assert [o["seed"] for o in t["outcomes"]] == [3, 4]
    for o in t["outcomes"]:
        assert o["scenario"] == str(worlds / f"gap-{o['seed']}.yaml")
        assert f"expect: {o['expect']}" in pathlib.Path(o["scenario"]).read_text()
        if o["outcome"] == "cannot_complete":
            assert o["judgement"] in ("confirmed_cannot", "false_cannot")
        elif o["outcome"] == "completed":
            assert o["judgement"] in ("completed", "expectation_wrong")
        else:
            assert o["judgement"] == "failed"
    s = t["worlds_summary"]
    assert s["feasible"] + s["infeasible"] == 2
    assert s["feasible"] == sum(o["expect"] == "complete" for o in t["outcomes"])
    # the failure lines are the runs that did not end right, each with its file and judgement
    right = ("completed", "confirmed_cannot")
    assert [(f["seed"], f["scenario"], f["judgement"]) for f in t["failures"]] == [
        (o["seed"], o["scenario"], o["judgement"]) for o in t["outcomes"]
        if o["judgement"] not in right]


def test_generated_batch_bad_arguments_raise(source, tmp_path):
    with pytest.raises(rampart.InputError, match="exactly one"):
        rampart.batch(source / NO_BUILD, generate="gap", runs=1)
    with pytest.raises(rampart.InputError, match="exactly one"):
        rampart.batch(runs=1)
    with pytest.raises(rampart.InputError) as e:
        rampart.batch(source / NO_BUILD, worlds=tmp_path / "w", runs=1)
    assert e.value.file == "worlds"
    with pytest.raises(rampart.InputError, match="gap widths"):
        rampart.batch(generate="gap", runs=1, worlds=tmp_path / "w", gap_min=0.4, gap_max=0.1)
    assert not (tmp_path / "w" / "gap-1.yaml").exists()
    with pytest.raises(rampart.InputError, match="unknown world family .bridge."):
        rampart.batch(generate="bridge", runs=1, worlds=tmp_path / "w")

def test_bad_mission_arguments_raise(source, tmp_path):
    with pytest.raises(rampart.InputError) as e:
        rampart.run(tmp_path / "none.yaml")
    assert e.value.file == str(tmp_path / "none.yaml")
    with pytest.raises(rampart.InputError, match="fault_scale"):
        rampart.run(source / NO_BUILD, 1, fault_scale=float("nan"))
    with pytest.raises(rampart.InputError, match="runs"):
        rampart.batch(source / NO_BUILD, runs=0)
    with pytest.raises(rampart.InputError, match="jobs"):
        rampart.batch(source / NO_BUILD, jobs=65)
    with pytest.raises(TypeError, match="scenario: expected a path"):
        rampart.run(None)


@pytest.mark.parametrize("call", [
    "rampart.batch(scenario, runs=200, jobs=2)",
    "rampart.run(scenario, 1)",
])
def test_ctrl_c_stops_a_long_call_with_keyboard_interrupt(source, call):
    script = textwrap.dedent(f"""
        import sys, time, rampart
        scenario = {str(source / EXPERIMENT1)!r}
        print("started", flush=True)
        t0 = time.monotonic()
        try:
            {call}
        except KeyboardInterrupt:
            print("interrupted after %.1f s" % (time.monotonic() - t0), flush=True)
            sys.exit(7)
        sys.exit(0)
    """)
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(rampart.__file__).resolve().parents[1]))
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                         env=env)
    assert p.stdout.readline().strip() == "started"
    time.sleep(1.5)  # inside the C++ call, the GIL released
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=120)
    waited = time.monotonic() - sent
    assert p.returncode == 7, out
    assert "interrupted" in out
    print(f"{call}: KeyboardInterrupt {waited:.2f} s after SIGINT")
    # the runs in flight stop at their next simulated command period: far sooner than a whole
    # run (several seconds here) or the 200 runs
    assert waited < 5.0, f"{waited:.1f} s from SIGINT to KeyboardInterrupt"
