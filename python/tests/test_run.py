# gyrobench.run against `gyrobench run --json`: the same document, arrays to the bit.
import numpy as np
import pytest

import gyrobench


def _same_document(py, cli):
    assert list(py.keys()) == list(cli.keys())
    for key, value in cli.items():
        if key in ("times", "states", "reference"):
            assert np.array_equal(py[key], np.array(value)), key
        else:
            assert py[key] == value, key


# One solver of each kind (exact, fixed-step, adaptive one-step, multistep, implicit with a
# Jacobian), on a closed-form case and an invariant one.
@pytest.mark.parametrize("case_id", ["r3-fixed-base", "r6-schuler"])
@pytest.mark.parametrize("solver", ["expm", "rk4", "dopri5", "adams_bashforth_moulton", "rosenbrock4"])
def test_run_is_the_clis(cli_json, case_id, solver):
    _same_document(gyrobench.run(case_id, solver), cli_json("run", case_id, "--solver", solver, "--json"))


def test_options_are_the_clis(cli_json):
    py = gyrobench.run(gyrobench.Case("r4-rolling"), "dopri5", rtol=1e-6, atol=1e-9)
    _same_document(py, cli_json("run", "r4-rolling", "--solver", "dopri5", "--rtol", "1e-6", "--atol", "1e-9", "--json"))
    py = gyrobench.run("r4-rolling", "rk4", dt=0.5)
    _same_document(py, cli_json("run", "r4-rolling", "--solver", "rk4", "--dt", "0.5", "--json"))


def test_complex_form_is_the_clis(cli_json):
    _same_document(gyrobench.run("r3-fixed-base", "dopri5", complex_form=True),
                   cli_json("run", "r3-fixed-base", "--solver", "dopri5", "--complex", "--json"))


def test_case_file_run_is_the_clis(cli_json, source_dir):
    path = source_dir / "examples/cases/turning-circle.toml"
    _same_document(gyrobench.run(gyrobench.Case.from_file(path), "expm"),
                   cli_json("run", "--case-file", str(path), "--solver", "expm", "--json"))


def test_verify_is_the_clis(cli, tmp_path):
    # The whole verification, every case with every solver: the same checks, claims and the
    # papers' equations accounted for, to the last digit of every number (about a second each).
    import json

    out = tmp_path / "v.json"
    code, _, err = cli("verify", "--json", str(out))
    assert code == 0, err
    cli_doc = json.loads(out.read_text())
    py_doc = gyrobench.verify()
    for key in ("checks", "claims", "equations", "solvers"):
        assert py_doc[key] == cli_doc[key], key


def test_verify_takes_a_cases_parameters():
    # A Case at parameters of its own is verified at them, not at its defaults.
    at = gyrobench.verify(gyrobench.Case("r3-fixed-base", s=0.05), "dopri5")
    default = gyrobench.verify("r3-fixed-base", "dopri5")
    assert at["cases"][0]["parameters"]["s"] == 0.05
    assert default["cases"][0]["parameters"]["s"] == 0.01
    assert [r["detail"] for r in at["checks"]] != [r["detail"] for r in default["checks"]]


def test_run_solver_is_run_for_a_python_solve():
    # The NumPy RK4 at the step of Boost.Odeint's rk4: the same document, the same rhs count (4 a
    # step), states equal to rounding (the sums are the same up to their order: 1e-12 of the
    # state's scale is 10^4 eps over 240 steps).
    from conftest import rk4_solve

    ours = gyrobench.run("r3-fixed-base", "rk4", dt=2.5)
    py = gyrobench.run_solver("r3-fixed-base", rk4_solve(), "np_rk4_run", kind="fixed_step", order=4, dt=2.5)
    assert list(py.keys()) == list(ours.keys())
    assert py["solver"] == "np_rk4_run" and py["options"] == ours["options"]
    assert py["counters"]["rhs_evals"] == ours["counters"]["rhs_evals"]
    scale = np.max(np.abs(ours["reference"]))
    assert np.max(np.abs(py["states"] - ours["states"])) <= 1e-12 * scale
