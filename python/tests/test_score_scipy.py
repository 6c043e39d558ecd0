# benchmarks/python/score_scipy.py on one case, two methods, two rungs: it runs, its document is
# the schema's (read back by gyrobench's own reader), and its verdicts are verify_solver's.
import json
import os
import subprocess
import sys

import gyrobench


def test_score_scipy_writes_the_schemas_document(source_dir, tmp_path):
    out = tmp_path / "scores.json"
    script = source_dir / "benchmarks/python/score_scipy.py"
    p = subprocess.run([sys.executable, str(script), "--out", str(out), "--quick", "--cases", "r3-fixed-base",
                        "--methods", "RK45,BDF", "--repetitions", "1"], capture_output=True, text=True,
                       env=dict(os.environ), check=False)
    assert p.returncode == 0, p.stderr
    text = out.read_text()
    assert gyrobench.scores_json(text) == text  # written by the schema's writer: a fixed point
    doc = json.loads(text)
    import scipy

    assert doc["environment"]["scipy"] == scipy.__version__
    ids = {s["id"]: s for s in doc["solvers"]}
    assert ids["scipy_rk45"]["family"] == f"SciPy {scipy.__version__}"
    assert ids["scipy_rk45"]["origin"] == "third-party"
    assert ids["dopri5"]["family"] == "Boost.Odeint"
    assert ids["dopri5"]["origin"] == "built-in"
    # RK45 and BDF keep their tolerance on the fixed-base vertical (measured: slopes 1.00 and
    # 0.82 over rtol 1e-4..1e-12, accuracy 2.1e-10 and 4.9e-9 within their step bounds).
    checks = {(r["solver"], r["check"]): r["verdict"] for r in doc["checks"]}
    assert checks == {("scipy_rk45", "accuracy"): "pass", ("scipy_rk45", "tolerance"): "pass",
                      ("scipy_bdf", "accuracy"): "pass", ("scipy_bdf", "tolerance"): "pass"}
    # Work rows for both methods and gyrobench's solvers, errors falling with rtol.
    rk45 = [r for r in doc["work"] if r["solver"] == "scipy_rk45"]
    assert [r["rung"] for r in rk45] == ["rtol=1e-04", "rtol=1e-08"]
    assert rk45[1]["rel_error"] < rk45[0]["rel_error"]
    assert any(r["solver"] == "expm" and r["rel_error"] < 1e-12 for r in doc["work"])


def test_score_scipy_refuses_bad_arguments(source_dir, tmp_path):
    script = source_dir / "benchmarks/python/score_scipy.py"
    for args, msg in [(["--cases", "r9-short-period"], "not a case solvers are judged on"),
                      (["--methods", "Euler"], "not a solve_ivp method"),
                      (["--repetitions", "0"], "at least 1")]:
        p = subprocess.run([sys.executable, str(script), "--out", str(tmp_path / "s.json"), *args],
                           capture_output=True, text=True, check=False)
        assert p.returncode == 2 and p.stderr.count("\n") == 1 and msg in p.stderr, p.stderr
    assert not (tmp_path / "s.json").exists()
