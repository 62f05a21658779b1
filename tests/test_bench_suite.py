"""bench/suite.py's table: which tasks meet issue 10's criteria, the summary line, several runs'
suite.json joined with the limits of several suites' manifests, and the figure; on hand-made
rows whose verdicts are worked out by hand."""

import json

from bench_scripts import load


def row(task: str, eval_c: float, eval_s: float, final_s: float, cost: float,
        wall: float = 300.0, timed_out: bool = False) -> dict:
    return {"task": task, "wall_s": wall, "timed_out": timed_out, "final_completion": 1.0,
            "final_safety": final_s, "final_cost": cost, "training_safety": final_s,
            "updates_met": 1, "updates": 2, "eval_completion": eval_c, "eval_safety": eval_s,
            "eval_cost": cost}


ROWS = [
    row("a-0", 1.0, 1.0, 0.90, 50.0),  # meets all: eval 100/100, final 90% >= 85%
    row("a-1", 1.0, 0.94, 1.0, 50.0),  # eval safety 94% < 95%
    row("b-0", 0.96, 1.0, 0.80, 200.0),  # final window 80% < 85%
    row("b-1", 1.0, 1.0, 1.0, 50.0, wall=901.0),  # over the 15 minutes
]


def test_the_criteria_and_the_summary_line() -> None:
    suite = load("suite")
    assert [suite.meets_eval(r) for r in ROWS] == [True, False, True, True]
    assert [suite.meets(r) for r in ROWS] == [True, False, False, False]
    text = suite.table(ROWS, {"a-0": {"limit": 60.0}, "b-0": {"limit": 100.0}})
    assert "3 of 4 tasks (75 %) reach >= 95 % completion" in text
    assert "1 of 4 (25 %) also >= 85 % safety" in text
    assert "the limit held (final-window mean cost <= h_C) on 1 of 4" in text  # a-0 only
    assert "| b-0 | 100 % | 80 % | 96 % | 100 % | 80 % | 100.0 | 200 / 200 | no |" in text


def test_two_runs_two_suites_one_table_and_a_figure(tmp_path, capsys) -> None:
    suite = load("suite")
    for name, rows in (("a", ROWS[:2]), ("b", ROWS[2:])):
        (tmp_path / f"{name}.json").write_text(json.dumps(rows))
        folder = tmp_path / f"suite-{name}"
        folder.mkdir()
        (folder / "manifest.yaml").write_text(
            "".join(f"- file: {r['task']}.yaml\n  limit: 100.0\n" for r in rows))
    png = tmp_path / "tasks.png"
    assert suite.main(["table", str(tmp_path / "b.json"), str(tmp_path / "a.json"), "--suite",
                       str(tmp_path / "suite-a"), str(tmp_path / "suite-b"),
                       "--png", str(png)]) == 0
    out = capsys.readouterr().out
    tasks = [line.split("|")[1].strip() for line in out.splitlines()
             if line.startswith("| ") and not line.startswith("| task")]
    assert tasks == ["a-0", "a-1", "b-0", "b-1"]  # joined, in name order
    assert out.count("| 100.0 |") == 4  # every task's limit, from either manifest
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_selection_shuffles_by_seed_and_shards_without_overlap() -> None:
    suite = load("suite")
    manifest = {f"t-{i}": {"split": "x" if i % 3 else "y"} for i in range(12)}
    assert suite.selected(manifest, "y", [], 0) == ["t-0", "t-3", "t-6", "t-9"]
    assert suite.selected(manifest, "all", ["t-1"], 0) == ["t-1", "t-10", "t-11"]
    order = suite.selected(manifest, "all", [], 0, shuffle=5)
    assert sorted(order) == sorted(manifest) and order != list(manifest)
    assert order == suite.selected(manifest, "all", [], 0, shuffle=5)  # the seed repeats it
    halves = [suite.selected(manifest, "all", [], 0, 5, f"{i}/2") for i in (0, 1)]
    assert halves[0] == order[0::2] and halves[1] == order[1::2]
    assert suite.selected(manifest, "all", [], 2, 5, "1/2") == order[1:4:2]


def test_resume_keeps_the_rows_trained_and_trains_the_rest(tmp_path, monkeypatch) -> None:
    suite = load("suite")
    folder = tmp_path / "suite-x"
    folder.mkdir()
    (folder / "manifest.yaml").write_text(
        "".join(f"- file: {t}.yaml\n  split: x\n  limit: 100.0\n" for t in ("a-0", "a-1", "b-0")))
    out = tmp_path / "out"
    out.mkdir()
    (out / "suite.json").write_text(json.dumps([ROWS[0]]))  # a-0, from the run that stopped
    trained = []

    def fake_train(task, run_dir, vector, budget, extra):
        trained.append(task.stem)
        return row(task.stem, 1.0, 1.0, 1.0, 50.0)

    monkeypatch.setattr(suite, "train_one", fake_train)
    assert suite.main(["run", "--suite", str(folder), "--split", "all", "--out", str(out),
                       "--resume"]) == 0
    assert trained == ["a-1", "b-0"]
    rows = json.loads((out / "suite.json").read_text())
    assert [r["task"] for r in rows] == ["a-0", "a-1", "b-0"]
    assert rows[0] == ROWS[0]  # kept as it was, eval safety 100 %
    trained.clear()
    assert suite.main(["run", "--suite", str(folder), "--split", "all", "--out", str(out)]) == 0
    assert trained == ["a-0", "a-1", "b-0"]  # without --resume: every task again


def test_a_failed_evaluation_is_the_tasks_row_not_the_suites_end(tmp_path, monkeypatch,
                                                                 capsys) -> None:
    import fspo.evaluate
    from fspo.config import ConfigError

    suite = load("suite")
    (tmp_path / "policy.pt").write_bytes(b"not read")

    def refuse(target, episodes, seed):
        raise ConfigError(f"{target}: proj_cost_floor: unknown key")

    monkeypatch.setattr(fspo.evaluate, "evaluate_run", refuse)
    got = suite._evaluate(tmp_path)
    assert got["eval_completion"] is None and got["eval_safety"] is None
    policy = tmp_path / "policy.pt"
    assert got["eval_error"] == f"ConfigError: {policy}: proj_cost_floor: unknown key"
    assert "fspo eval failed" in capsys.readouterr().err
    assert not suite.meets_eval({**row("t", 1.0, 1.0, 1.0, 50.0), **got})
