# gyrobench.list_cases / list_solvers / Case against the command line: the same listings, the
# same reference to the bit, the problem read back consistently.
import numpy as np
import pytest

import gyrobench


def test_version_is_the_command_lines(cli, source_dir):
    # One version everywhere: the module's, the program's first line, CMake's project version.
    rc, out, _ = cli("--version")
    assert rc == 0
    assert out.splitlines()[0] == "gyrobench " + gyrobench.__version__
    cmake = (source_dir / "CMakeLists.txt").read_text()
    assert f"project(gyrobench VERSION {gyrobench.__version__} " in cmake


def test_listings_are_the_command_lines(cli_json):
    listed = cli_json("list", "--json")
    assert gyrobench.list_cases() == listed["cases"]
    assert gyrobench.list_solvers() == listed["solvers"]


# r3-fixed-base: a closed-form reference; r6-schuler: an invariant case; the zig-zag case file:
# a recorded manoeuvre whose reference is the exact propagator (its own solve).
@pytest.mark.parametrize("case_id", ["r3-fixed-base", "r6-schuler", "r4-rolling"])
def test_reference_is_the_clis_to_the_bit(cli_json, case_id):
    doc = cli_json("run", case_id, "--solver", "expm", "--json")
    c = gyrobench.Case(case_id)
    assert np.array_equal(c.times, np.array(doc["times"]))
    # JSON carries a double's shortest round-trip digits: equality is to the bit.
    assert np.array_equal(c.reference(), np.array(doc["reference"]))
    assert c.state_names == doc["state_names"]
    assert c.parameters == dict(doc["parameters"])


def test_case_file_reference_is_the_clis(cli_json, source_dir):
    path = source_dir / "examples/cases/zigzag-20-20.toml"
    doc = cli_json("run", "--case-file", str(path), "--solver", "dopri5", "--json")
    c = gyrobench.Case.from_file(path)
    assert c.file == str(path)
    assert np.array_equal(c.reference(), np.array(doc["reference"]))
    # A reference at times of one's own: the same solve read at other instants.
    mid = (c.times[:-1] + c.times[1:]) / 2
    assert c.reference(mid).shape == (len(mid), 4)


def test_parameters_reach_the_case(cli_json):
    doc = cli_json("run", "r3-fixed-base", "--solver", "expm", "--set", "s=0.05", "--set", "T=600", "--json")
    c = gyrobench.Case("r3-fixed-base", s=0.05, T=600)
    assert c.t_end == 600
    assert np.array_equal(c.reference(), np.array(doc["reference"]))


def test_times_are_a_read_only_view():
    c = gyrobench.Case("r3-fixed-base")
    t = c.times
    assert not t.flags.writeable
    with pytest.raises(ValueError):
        t[0] = 1.0
    del c  # the array keeps the case alive
    assert t[-1] == 1200.0


def test_segments_bound_the_pieces():
    # r3-fixed-base runs on a fixed base: one piece.  The zig-zag changes course: break points
    # inside, sorted, from t0 to t_end.
    c = gyrobench.Case("r3-fixed-base")
    assert list(c.segments) == [c.t0, c.t_end]


def test_case_file_segments(source_dir):
    c = gyrobench.Case.from_file(source_dir / "examples/cases/zigzag-20-20.toml")
    s = c.segments
    assert s[0] == c.t0 and s[-1] == c.t_end and len(s) > 2
    assert np.all(np.diff(s) > 0)


# rhs against the reference: on a piece without inputs' corners, the closed form's derivative
# (central difference, step 1e-3 s: truncation (h^2/6)|x'''| ~ 1e-7 |x'|·(rate·h)^2 below 1e-12
# relative at rates <= 0.05/s, rounding eps|x|/h ~ 1e-13 |x|/1e-3 relative to |x'| ~ rate·|x|,
# i.e. ~1e-9) -> tolerance 1e-6 of |x'|.
def test_rhs_is_the_references_derivative():
    c = gyrobench.Case("r3-fixed-base")
    h = 1e-3
    for t in [100.0, 555.5, 1000.0]:
        x = c.reference([t])[0]
        fd = (c.reference([t + h])[0] - c.reference([t - h])[0]) / (2 * h)
        f = c.rhs(t, x)
        assert np.max(np.abs(f - fd)) <= 1e-6 * np.max(np.abs(f))


# The Jacobian against rhs: the vertical is linear in x, so a difference of rhs is J's column to
# rounding (|J| |dx| eps / |dx| ~ 1e-16 |J|; 1e-12 leaves room for the cancellation of rhs at a
# state of size 1e-3).
def test_jacobian_is_rhs_derivative():
    c = gyrobench.Case("r4-rolling")
    x = c.x0
    J = c.jacobian(10.0, x)
    for j in range(4):
        dx = np.zeros(4)
        dx[j] = 1e-3
        col = (c.rhs(10.0, x + dx) - c.rhs(10.0, x - dx)) / 2e-3
        assert np.max(np.abs(col - J[:, j])) <= 1e-12 * max(1.0, np.max(np.abs(J)))


def test_stub_names_every_public_name(source_dir):
    # gyrobench.pyi is what editors complete: every public function and Case member is in it.
    import ast

    tree = ast.parse((source_dir / "python/gyrobench.pyi").read_text())
    top = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    module = {n for n in dir(gyrobench) if not n.startswith("_")}
    assert module == top
    case = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Case")
    members = {n.name for n in case.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
    assert {n for n in dir(gyrobench.Case) if not n.startswith("_")} == members
