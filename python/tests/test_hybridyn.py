"""The Python module against the C++ library through another path (the
command-line program of the same build), finite differences and round trips."""
import math
import multiprocessing
import os
import pathlib
import pickle
import re
import shutil
import warnings

import numpy as np
import pytest

import hybridyn
from conftest import (SOURCE_DIR, cli_error_message, cli_json, have_generator, have_urdf, run_cli, state_argument)

CASE_STATES = [("alpha", 10.0), ("alpha", 30.0), ("alpha", 60.0), ("beta", 20.0), ("beta", 45.0)]


def named_values(d, names):
    """The values of a {name: value} JSON object in the order of names."""
    assert list(d) == list(names)
    return np.array([d[n] for n in names])


# ---- names and sizes ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", hybridyn.shipped_models())
def test_names_and_sizes_match_the_command_line(name):
    m = hybridyn.Model(name)
    info = cli_json("info", "--model", name)
    assert (m.nq, m.nc, m.nu, m.np) == (info["nq"], info["nc"], info["nu"], info["np"])
    assert m.coordinate_names == [c["name"] for c in info["coordinates"]]
    assert m.coordinate_units == [c["unit"] for c in info["coordinates"]]
    assert [info["coordinates"][i]["effort"] for i in m.actuated_coordinates] == m.effort_names
    assert m.constraint_names == info["constraints"]
    assert m.parameter_names == list(info["parameters"])
    assert m.parameters == info["parameters"]
    np.testing.assert_array_equal(m.reference_pose, named_values(info["reference_pose"], m.coordinate_names))
    for names in (m.coordinate_names, m.effort_names, m.parameter_names, m.constraint_names):
        assert all(isinstance(s, str) for s in names)


def test_unknown_model_lists_the_shipped_ones():
    with pytest.raises(ValueError, match=r"unknown model 'robot9' \(shipped: 3prs_rrp, 3prs_rrp_extended, fourbar"):
        hybridyn.Model("robot9")


# ---- dynamics against the C++ results ----------------------------------------------------------

@pytest.mark.parametrize("study,t", CASE_STATES)
def test_efforts_match_the_command_line_at_the_case_study_states(prs3, study, t):
    q, qd, qdd = hybridyn.case_sample(prs3, study, t)
    r = prs3.inverse_dynamics(q, qd, qdd)
    assert r.efforts.dtype == np.float64 and r.efforts.shape == (prs3.nu,)
    assert r.multipliers.shape == (prs3.nc,)
    out = cli_json("id", "--state", state_argument(q, qd, qdd))
    np.testing.assert_allclose(r.efforts, named_values(out["efforts"], prs3.effort_names), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(r.multipliers, named_values(out["multipliers"], prs3.constraint_names),
                               rtol=1e-12, atol=1e-12)
    assert r.condition == pytest.approx(out["condition"], rel=1e-12)


@pytest.mark.parametrize("study,t", CASE_STATES)
def test_case_sample_matches_the_command_lines_case_study(prs3, study, t):
    """The state of case_sample, through inverse dynamics, against `hybridyn id --case` (its own sample)."""
    q, qd, qdd = hybridyn.case_sample(prs3, study, t)
    text = run_cli("id", "--case", study, "--time", repr(t))[0]
    line = re.search(r"efforts \(Lagrange\)\s*:(.*)", text).group(1)
    cli = dict((k, float(v)) for k, v in re.findall(r"(\w+)=(\S+)", line))
    r = prs3.inverse_dynamics(q, qd, qdd)
    # printed with 9 significant digits: a relative rounding error of at most 5e-9
    np.testing.assert_allclose(r.efforts, [cli[n] for n in prs3.effort_names], rtol=6e-9, atol=1e-12)


@pytest.mark.parametrize("name", ["3prs_rrp", "fourbar", "fivebar", "delta", "stewart_ups", "puma560"])
def test_forward_inverse_dynamics_round_trip(name):
    m = hybridyn.Model(name)
    rng = np.random.default_rng(7)
    roles = m.coordinate_roles()
    q0 = m.reference_pose
    a = q0[roles["actuated"]] + 0.01 * rng.standard_normal(m.nu)
    q = m.forward_kinematics(a, seed=q0)
    qd = m.consistent_rates(q, 0.1 * rng.standard_normal(m.nq))
    qdd = m.consistent_accelerations(q, qd, 0.2 * rng.standard_normal(m.nq))
    r = m.inverse_dynamics(q, qd, qdd)
    f = m.forward_dynamics(q, qd, r.efforts)
    np.testing.assert_allclose(f.qdd, qdd, rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(f.multipliers, r.multipliers, rtol=1e-7, atol=1e-7 * max(1, np.abs(r.multipliers).max(initial=0)))


def test_forward_kinematics_matches_the_command_line(prs3):
    a = [0.06, 0.07, 0.05, 0.1, 0.3, 0.02]
    q = prs3.forward_kinematics(a)
    out = cli_json("fk", "--actuated", ",".join(map(repr, a)))
    np.testing.assert_allclose(q, named_values(out["q"], prs3.coordinate_names), rtol=0, atol=1e-13)
    assert np.abs(prs3.constraints(q)).max() < 1e-12
    roles = prs3.coordinate_roles()
    np.testing.assert_array_equal(q[roles["actuated"]], a)


def test_forward_kinematics_without_a_seed_keeps_the_reference_mode(prs3):
    # The four-bar 2.5 rad from its reference crank angle: followed, the rocker
    # stays on the reference pose's side of the coupler (sin(theta3 - theta1 -
    # theta2) keeps its sign); one solve from the reference pose flips it.
    m = hybridyn.Model("fourbar")
    ref = m.reference_pose
    side = lambda q: np.sin(q[2] - q[0] - q[1])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        q = m.forward_kinematics([ref[0] - 2.5])
    assert side(q) * side(ref) > 0
    assert side(m.forward_kinematics([ref[0] - 2.5], seed=ref)) * side(ref) < 0
    # Where the straight line of the actuated values leaves the workspace: one
    # solve from the reference pose, and a RuntimeWarning that says so.
    far = [0.9356232236700424, 0.15216447632605132, -0.032906454811447564, -0.3362363754693054,
           0.29314670952726624, 0.024467622221190772]
    with pytest.warns(RuntimeWarning, match="not followed from the reference pose \\(step 17 of 29"):
        q = prs3.forward_kinematics(far)
    np.testing.assert_array_equal(q, prs3.forward_kinematics(far, seed=prs3.reference_pose))


def test_batch_matches_the_scalar_call(prs3):
    states = [hybridyn.case_sample(prs3, "alpha", t) for t in np.linspace(1, 40, 25)]
    Q, QD, QDD = (np.array([s[k] for s in states]) for k in range(3))
    R = prs3.inverse_dynamics_batch(Q, QD, QDD)
    assert R.efforts.shape == (25, prs3.nu) and R.multipliers.shape == (25, prs3.nc) and R.condition.shape == (25,)
    for i, (q, qd, qdd) in enumerate(states):
        r = prs3.inverse_dynamics(q, qd, qdd)
        np.testing.assert_array_equal(R.efforts[i], r.efforts)
        np.testing.assert_array_equal(R.multipliers[i], r.multipliers)
        assert R.condition[i] == r.condition
    # Lists and Fortran order are converted; the result does not change.
    R2 = prs3.inverse_dynamics_batch(np.asfortranarray(Q), QD.tolist(), QDD)
    np.testing.assert_array_equal(R2.efforts, R.efforts)
    empty = prs3.inverse_dynamics_batch(np.zeros((0, prs3.nq)), np.zeros((0, prs3.nq)), np.zeros((0, prs3.nq)))
    assert empty.efforts.shape == (0, prs3.nu)
    # The lane width the rows go in: 4 in a build for AVX, else 2.
    assert hybridyn.LANES in (2, 4) and isinstance(hybridyn.LANES, int)


def test_forward_dynamics_batch_rows_are_the_single_calls(prs3):
    states = [hybridyn.case_sample(prs3, "alpha", t) for t in np.linspace(0.5, 45, 61)]
    Q, QD, QDD = (np.array([s[k] for s in states]) for k in range(3))
    U = prs3.inverse_dynamics_batch(Q, QD, QDD).efforts
    R = prs3.forward_dynamics_batch(Q, QD, U)
    assert R.qdd.shape == (61, prs3.nq) and R.multipliers.shape == (61, prs3.nc)
    bits = lambda a: np.ascontiguousarray(a).view(np.uint64)
    for i in range(len(Q)):  # bit for bit, rows done kLanes at a time or alone (the last ones)
        r = prs3.forward_dynamics(Q[i], QD[i], U[i])
        np.testing.assert_array_equal(bits(R.qdd[i]), bits(r.qdd))
        np.testing.assert_array_equal(bits(R.multipliers[i]), bits(r.multipliers))
    # The efforts of the case accelerations give them back (the KKT solve against the inverse one).
    np.testing.assert_allclose(R.qdd, QDD, rtol=0, atol=1e-9 * (1 + np.abs(QDD).max()))
    for threads in (0, 2, 3):
        np.testing.assert_array_equal(bits(prs3.forward_dynamics_batch(Q, QD, U, threads=threads).qdd), bits(R.qdd))
    # Errors name the lowest row, in the single call's words.
    U2 = U.copy()
    U2[7, 2] = np.nan
    with pytest.raises(ValueError, match=r"^U: expected finite values, got nan at U\[7, 2\] \(F3\)$"):
        prs3.forward_dynamics_batch(Q, QD, U2)
    Q2 = Q.copy()
    Q2[9, 0] += 1e-3
    with pytest.raises(ValueError, match=r"^row 9: forward_dynamics: q does not satisfy the constraints"):
        prs3.forward_dynamics_batch(Q2, QD, U, threads=2)
    prs3.forward_dynamics_batch(Q2, QD, U, allow_inconsistent=True)
    U3 = U.copy()
    U3[11, :] = U3[5, :] = 1.7e308  # accelerations that overflow
    with pytest.raises(ValueError) as single:
        prs3.forward_dynamics(Q[5], QD[5], U3[5])
    for threads in (1, 2):
        with pytest.raises(ValueError) as e:
            prs3.forward_dynamics_batch(Q, QD, U3, threads=threads)
        assert str(e.value) == "row 5: " + str(single.value)
    with pytest.raises(ValueError, match=r"^U: expected a 2-D array of shape \(61, 6\) \(nu per row\), got an array of shape \(61, 2\)$"):
        prs3.forward_dynamics_batch(Q, QD, U[:, :2])
    empty = prs3.forward_dynamics_batch(np.zeros((0, prs3.nq)), np.zeros((0, prs3.nq)), np.zeros((0, prs3.nu)))
    assert empty.qdd.shape == (0, prs3.nq)
    # With friction, and with a torque that changes with time, at another time.
    for m in (hybridyn.Model("fourbar").with_parameter("c", 0.7),
              hybridyn.Model("fourbar_spring").with_parameter("Ta", 0.3)):
        rows = []
        for k in range(9):
            a = m.reference_pose[m.actuated_coordinates] + 0.05 * k
            q = m.forward_kinematics(a, seed=m.reference_pose)
            rows.append((q, m.consistent_rates(q, np.full(m.nq, 0.4 - 0.1 * k)), np.full(m.nu, 0.2 * k - 0.5)))
        Qm, QDm, Um = (np.array([r[j] for r in rows]) for j in range(3))
        at = {}
        for time in (0.0, 0.7):
            B = at[time] = m.forward_dynamics_batch(Qm, QDm, Um, time=time, threads=2)
            for i in range(len(rows)):
                r = m.forward_dynamics(Qm[i], QDm[i], Um[i], time=time)
                np.testing.assert_array_equal(bits(B.qdd[i]), bits(r.qdd))
                np.testing.assert_array_equal(bits(B.multipliers[i]), bits(r.multipliers))
        if m.name == "fourbar_spring":  # the time is seen
            assert not np.array_equal(at[0.0].qdd, at[0.7].qdd)


def test_batch_on_worker_threads_is_the_same(prs3):
    states = [hybridyn.case_sample(prs3, "alpha", t) for t in np.linspace(0.5, 45, 60)]
    Q, QD, QDD = (np.array([s[k] for s in states]) for k in range(3))
    R1 = prs3.inverse_dynamics_batch(Q, QD, QDD)
    for threads in (0, 2, 3):
        R = prs3.inverse_dynamics_batch(Q, QD, QDD, threads=threads)
        np.testing.assert_array_equal(R.efforts, R1.efforts)
        np.testing.assert_array_equal(R.multipliers, R1.multipliers)
        np.testing.assert_array_equal(R.condition, R1.condition)
    # The lowest failing row, with the single call's exception type and message.
    # Finite accelerations whose efforts overflow (26 kg of platform times 1e308 m/s^2).
    z = prs3.coordinate_index("qz")
    QDD[41, z] = 1e308
    QDD[17, z] = 1e308
    with pytest.raises(Exception) as single:
        prs3.inverse_dynamics(Q[17], QD[17], QDD[17])
    with pytest.raises(type(single.value)) as e:
        prs3.inverse_dynamics_batch(Q, QD, QDD, threads=2)
    assert str(e.value) == "row 17: " + str(single.value)
    with pytest.raises(ValueError, match=r"^threads: expected 0 \(all cores\) or 1 to 4096 worker threads, got -1$"):
        prs3.inverse_dynamics_batch(Q, QD, QDD, threads=-1)
    # A value that is not finite: the lowest such row is named, whichever array it is in.
    QD2, QDD2 = QD.copy(), QDD.copy()
    QD2[20, 0] = np.nan
    QDD2[3, 0] = np.inf
    with pytest.raises(ValueError, match=r"^QDD: expected finite values, got inf at QDD\[3, 0\] \(d15\)$"):
        prs3.inverse_dynamics_batch(Q, QD2, QDD2)
    # A count that would take the machine's thread ids is refused before any starts.
    with pytest.raises(ValueError, match=r"^threads: expected 0 \(all cores\) or 1 to 4096 worker threads, got 1000000$"):
        prs3.inverse_dynamics_batch(Q, QD, QDD, threads=10**6)
    QDD[41, z] = QDD[17, z] = 0.0
    # A sweep over thread counts keeps the pools of the last four counts only:
    # without that, counts 20 to 29 would leave 245 threads waiting.
    tasks = lambda: len(os.listdir("/proc/self/task"))
    before = tasks()
    for threads in range(20, 30):
        R = prs3.inverse_dynamics_batch(Q, QD, QDD, threads=threads)
        np.testing.assert_array_equal(R.efforts, R1.efforts)
    assert tasks() - before <= 26 + 27 + 28 + 29, tasks() - before
    after = tasks()
    prs3.inverse_dynamics_batch(Q, QD, QDD, threads=26)  # kept: no thread started
    assert tasks() == after
    # States that are no motion (rows 23 and 51 off the constraints, row 40's
    # rates): whatever the thread count, the lowest one is named, in the
    # single call's words.
    Q[51, z] += 1e-3
    Q[23, z] += 1e-3
    QD[40, z] += 1.0
    with pytest.raises(ValueError) as single:
        prs3.inverse_dynamics(Q[23], QD[23], QDD[23])
    for threads in (1, 0, 2, 3):
        with pytest.raises(ValueError) as e:
            prs3.inverse_dynamics_batch(Q, QD, QDD, threads=threads)
        assert str(e.value) == "row 23: " + str(single.value), threads
    Q[23, z] -= 1e-3
    with pytest.raises(ValueError, match=r"^row 40: inverse_dynamics: qd violates the velocity constraints"):
        prs3.inverse_dynamics_batch(Q, QD, QDD, threads=3)


# ---- the terms against finite differences and identities ---------------------------------------

def test_terms_against_finite_differences_and_identities(prs3):
    q, qd, qdd = hybridyn.case_sample(prs3, "alpha", 25.0)
    n, eps = prs3.nq, 1e-6
    J = prs3.constraint_jacobian(q)
    assert J.shape == (prs3.nc, n)
    M = prs3.mass_matrix(q)
    assert M.shape == (n, n)
    np.testing.assert_allclose(M, M.T, atol=1e-14)
    assert np.linalg.eigvalsh(M).min() > 0
    E = np.eye(n)
    J_fd = np.column_stack([(prs3.constraints(q + eps * E[i]) - prs3.constraints(q - eps * E[i])) / (2 * eps)
                            for i in range(n)])
    np.testing.assert_allclose(J, J_fd, atol=1e-7)
    g_fd = np.array([(prs3.potential_energy(q + eps * E[i]) - prs3.potential_energy(q - eps * E[i])) / (2 * eps)
                     for i in range(n)])
    np.testing.assert_allclose(prs3.gravity(q), g_fd, rtol=1e-6, atol=1e-6)
    assert prs3.kinetic_energy(q, qd) == pytest.approx(0.5 * qd @ M @ qd, rel=1e-12)
    # Jdot qd = d/ds [J(q + s qd)] qd at s = 0
    Jdot_fd = (prs3.constraint_jacobian(q + eps * qd) - prs3.constraint_jacobian(q - eps * qd)) / (2 * eps)
    np.testing.assert_allclose(prs3.constraint_bias(q, qd), Jdot_fd @ qd, atol=1e-8)
    tau = prs3.inverse_dynamics_residual(q, qd, qdd)
    np.testing.assert_allclose(tau, M @ qdd + prs3.velocity_product(q, qd) + prs3.gravity(q), rtol=1e-12, atol=1e-10)
    # The efforts and multipliers solve tau = J^T lambda + B u (the shipped model is frictionless).
    r = prs3.inverse_dynamics(q, qd, qdd)
    B = np.zeros((n, prs3.nu))
    B[prs3.actuated_coordinates, range(prs3.nu)] = 1
    np.testing.assert_allclose(J.T @ r.multipliers + B @ r.efforts, tau, rtol=1e-9, atol=1e-9)
    assert prs3.points(q).shape == (len(prs3.point_names), 3)
    assert prs3.frames(q).shape == (len(prs3.frame_names), 12)
    Jf = prs3.frame_jacobians(q)
    assert Jf.shape == (6 * len(prs3.jacobian_frames), n)
    # The velocity rows of a frame Jacobian: the rate of its origin (frames' last 3 columns).
    k = prs3.jacobian_frames[0]
    row = prs3.frame_names.index(k)
    v_fd = (prs3.frames(q + eps * qd)[row, 9:] - prs3.frames(q - eps * qd)[row, 9:]) / (2 * eps)
    np.testing.assert_allclose(Jf[3:6] @ qd, v_fd, atol=1e-8)


def test_spring_forces_are_the_spring_energys_gradient_and_part_of_the_applied_forces():
    # Every element on: the crank drive, its harmonic part, the tip force, the rocker torque, a damper.
    m = hybridyn.Model("fourbar_spring").with_parameters({"cs": 3.0, "Ta": 0.3, "Fx": 1.5, "Fy": -2.0, "Tr": 0.7})
    q, eps = m.reference_pose, 1e-6
    E = np.eye(m.nq)
    # At rest the damper is still: the springs' part is minus the gradient of their energy.
    grad = np.array([(m.spring_energy(q + eps * E[i]) - m.spring_energy(q - eps * E[i])) / (2 * eps) for i in range(m.nq)])
    Qs = m.spring_forces(q, np.zeros(m.nq))
    np.testing.assert_allclose(Qs, -grad, atol=1e-7)
    assert np.abs(Qs).max() > 1e-3
    # Moving, with the damper: what remains of Q is the other elements' (spring and damper off).
    qd = 0.7 * np.linspace(-1.0, 1.0, m.nq)
    off = m.with_parameters({"ks": 0.0, "cs": 0.0})
    np.testing.assert_allclose(m.applied_forces(q, qd, 0.3) - m.spring_forces(q, qd), off.applied_forces(q, qd, 0.3),
                               atol=1e-12)
    assert np.abs(m.spring_forces(q, qd) - Qs).max() > 1e-6  # the damper acts
    assert np.abs(off.applied_forces(q, qd, 0.3)).max() > 0.1  # the other elements act
    assert np.abs(off.spring_forces(q, qd)).max() == 0.0


def test_a_spring_of_zero_length_is_refused_not_returned_as_nan():
    # The slider on the anchor: the spring's direction is 0/0. Before, both returned [nan].
    m = hybridyn.Model("spring_mass")
    for call in (lambda: m.applied_forces([0.0], [0.0], 0.0), lambda: m.spring_forces([0.0], [0.0])):
        with pytest.raises(ValueError, match=r"generalized forces are not numbers \(NaN\) on x at this state: a spring "
                                             r"of zero length.*force elements: spring"):
            call()
    assert np.isfinite(m.spring_forces([0.1], [0.0])).all()  # off the anchor, a number


def test_singularity_measures_against_numpys_svd(prs3):
    q, _, _ = hybridyn.case_sample(prs3, "alpha", 20.0)
    s = prs3.singularity_measures(q)
    J = prs3.constraint_jacobian(q)
    roles = prs3.coordinate_roles()
    for block, cols in ((s.forward, roles["loop_passive"]), (s.inverse, roles["loop_actuated"])):
        sv = np.linalg.svd(J[:, cols], compute_uv=False)
        assert block.sigma_max == pytest.approx(sv.max(), rel=1e-10)
        assert block.sigma_min == pytest.approx(sv.min(), rel=1e-8)
        assert block.ratio == pytest.approx(sv.min() / sv.max(), rel=1e-8)
    assert s.forward_determinant == pytest.approx(np.linalg.det(J[:, roles["loop_passive"]]), rel=1e-9)
    # The repr names every field, each number to 17 digits (read back exactly).
    number = r"([-+0-9.eEnaif]+)"
    block = rf"BlockConditioning\(sigma_min={number}, sigma_max={number}\)"
    shown = re.fullmatch(rf"SingularityMeasures\(forward={block}, inverse={block}, forward_determinant={number}, "
                         rf"inverse_determinant={number}\)", repr(s))
    assert shown, repr(s)
    fields = [s.forward.sigma_min, s.forward.sigma_max, s.inverse.sigma_min, s.inverse.sigma_max,
              s.forward_determinant, s.inverse_determinant]  # J_a is 6 x 3 here: its determinant NaN
    assert math.isnan(s.inverse_determinant)
    assert all(float(x) == v or (math.isnan(float(x)) and math.isnan(v)) for x, v in zip(shown.groups(), fields))


def test_tool_inverse_kinematics_round_trip(prs3):
    q = prs3.forward_kinematics([0.06, 0.07, 0.05, 0.1, 0.3, 0.02])
    R, p = prs3.tool_pose(q)
    assert R.shape == (3, 3) and p.shape == (3,)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    ik = prs3.tool_inverse_kinematics(p, R)
    assert ik.error < 1e-10 and ik.undetermined == 0
    R2, p2 = prs3.tool_pose(ik.q)
    np.testing.assert_allclose(p2, p, atol=1e-10)
    np.testing.assert_allclose(R2, R, atol=1e-10)


def test_id_along_rows_far_apart_stays_in_the_reference_poses_mode(fourbar, tmp_path):
    """`id --trajectory` with the four-bar's crank 2.5 rad from one row to the next (rates given): the
    rows are followed along the spline in sub-steps, so the last row's pose is the reference pose's mode
    (forward_kinematics without a seed, theta3 = 1.714), not the other one a single Newton solve from the
    previous row lands in (theta3 = -1.069). Its efforts are those of inverse_dynamics at that pose, and
    those of the same motion sampled finely."""
    m = fourbar
    a0, a1 = 1.5708, -0.93531571
    rate = (a1 - a0) / 1.0
    results = []
    for rows in (2, 101):
        csv, out = tmp_path / f"rows{rows}.csv", tmp_path / f"rows{rows}_out.csv"
        t = np.linspace(0.0, 1.0, rows)
        csv.write_text("t,theta1,theta1_dot,theta1_ddot\n" + "".join(f"{s!r},{a0 + rate * s!r},{rate!r},0\n" for s in t))
        run_cli("id", "--model", "fourbar", "--trajectory", csv, "--out", out)
        results.append(np.loadtxt(out, delimiter=",", skiprows=1)[-1])
    q = m.forward_kinematics([a1])
    assert q[2] > 1.7 and q[2] < 1.72
    roles = m.coordinate_roles()
    qd = np.zeros(m.nq)
    qd[roles["actuated"][0]] = rate
    qd = m.consistent_rates(q, qd)
    qdd = m.consistent_accelerations(q, qd, np.zeros(m.nq))
    efforts = m.inverse_dynamics(q, qd, qdd).efforts
    np.testing.assert_allclose(results[0][1], efforts[0], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(results[0], results[1], rtol=1e-9, atol=1e-12)


def test_id_along_an_angle_read_modulo_2pi_is_the_unwrapped_motion(tmp_path):
    """The four-bar's crank turning once in 2 s, written as an encoder reports it (wrapped into
    [-pi, pi)) and with a UTF-8 byte order mark (a spreadsheet's "CSV UTF-8"): the column is unwrapped
    with a NOTE naming the step, and the efforts are those of the same motion written unwrapped. The
    spline through the 2 pi jump gave efforts of 1e5."""
    t = np.linspace(0.0, 2.0, 81)
    theta = 1.5708 + np.pi * t
    wrapped = (theta + np.pi) % (2 * np.pi) - np.pi
    plain, encoder = tmp_path / "plain.csv", tmp_path / "encoder.csv"
    plain.write_text("t,theta1\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(t, theta)))
    encoder.write_bytes(b"\xef\xbb\xbf" + ("t,theta1\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(t, wrapped))).encode())
    out = []
    for csv in (plain, encoder):
        target = tmp_path / (csv.stem + "_out.csv")
        stdout, _ = run_cli("id", "--model", "fourbar", "--trajectory", csv, "--out", target)
        out.append((stdout, np.loadtxt(target, delimiter=",", skiprows=1)))
    assert "NOTE" not in out[0][0]
    k = int(np.argmax(np.abs(np.diff(wrapped)) > np.pi)) + 1  # the row after the jump
    assert re.search(rf"NOTE: .*encoder.csv: theta1: the angle jumps by -6\.[0-9]+ rad from line {k + 1} to line {k + 2} "
                     r"\(t = [0-9.]+ to [0-9.]+ s\), more than pi: taken as read modulo 2 pi, and unwrapped \(1 such step\)",
                     out[1][0]), out[1][0]
    np.testing.assert_allclose(out[1][1], out[0][1], rtol=1e-9, atol=1e-9)
    assert np.abs(out[1][1][:, 1]).max() < 10  # T1, N m


def test_length_scale_is_the_farthest_point_and_info_prints_it(fourbar):
    """L: the largest distance of a named point or frame origin from the world origin at the reference
    pose (points and frames from the generated functions, here through Python), as `info --json` says."""
    q = fourbar.reference_pose
    far = max(np.linalg.norm(fourbar.points(q), axis=1).max(), np.linalg.norm(fourbar.frames(q)[:, 9:12], axis=1).max())
    assert fourbar.length_scale == pytest.approx(far, rel=1e-15)
    stdout, _ = run_cli("info", "--model", "fourbar", "--json")
    import json
    assert json.loads(stdout)["length_scale"] == fourbar.length_scale


def test_an_actuated_angle_of_1e9_rad_is_its_residue_mod_2pi(fourbar, tmp_path):
    """theta1 = 1e9 rad (a long run's unwrapped encoder): the pose is that of its residue mod 2 pi,
    computed here in 60-digit decimal arithmetic. Wrapped by the double's 2 pi (2.4e-16 short), the
    angle moved by 4e-8 rad and id --trajectory said the loops did not close."""
    from decimal import Decimal, getcontext
    getcontext().prec = 60
    pi = Decimal("3.14159265358979323846264338327950288419716939937510582097494")
    x = 1e9
    residue = float(Decimal(x) - 2 * pi * (Decimal(x) / (2 * pi)).to_integral_value())
    q = fourbar.forward_kinematics([x])
    near = fourbar.forward_kinematics([residue])
    assert abs(math.remainder(q[0] - residue, 2 * math.pi)) <= 2 ** -52  # within an ulp (0.5 <= residue < 1)
    for y in (1073741823.9, 123456789.123, -987654321.5, 7.0, -3.5):  # other turns, both signs
        r = float(Decimal(y) - 2 * pi * (Decimal(y) / (2 * pi)).to_integral_value())
        assert abs(math.remainder(fourbar.forward_kinematics([y])[0] - r, 2 * math.pi)) <= 2 * math.ulp(r), y
    np.testing.assert_allclose(q[1:], near[1:], rtol=0, atol=1e-11)
    # The same motion, 0.1 rad/s from 1e9 rad and from its residue: the same efforts.
    t = np.array([0.0, 0.1, 0.2, 0.3])
    outs = []
    for start, name in ((x, "big"), (residue, "small")):
        csv, target = tmp_path / f"{name}.csv", tmp_path / f"{name}_out.csv"
        csv.write_text("t,theta1,theta1_dot,theta1_ddot\n" + "".join(f"{a!r},{start + 0.1 * a!r},0.1,0\n" for a in t))
        run_cli("id", "--model", "fourbar", "--trajectory", csv, "--out", target)
        outs.append(np.loadtxt(target, delimiter=",", skiprows=1))
    # The rows' angles themselves are rounded to 1e9's spacing (1.2e-7 rad).
    np.testing.assert_allclose(outs[0], outs[1], rtol=1e-5, atol=1e-5)


# ---- simulation ---------------------------------------------------------------------------------

def test_simulate_matches_the_command_line(fourbar, tmp_path):
    """`hybridyn simulate --model fourbar --to 0.5` (reference pose, at rest, no efforts) and the same here."""
    csv = tmp_path / "sim.csv"
    run_cli("simulate", "--model", "fourbar", "--to", "0.5", "--csv", csv)
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    m = fourbar
    roles = m.coordinate_roles()
    q0 = m.forward_kinematics(m.reference_pose[roles["actuated"]], seed=m.reference_pose)
    qd0 = m.consistent_rates(q0, np.zeros(m.nq))
    traj = m.simulate(q0, qd0, 0.5)
    assert traj.q.shape == (len(traj.t), m.nq) and traj.qd.shape == traj.q.shape
    np.testing.assert_allclose(traj.t, data[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(traj.q, data[:, 1:1 + m.nq], rtol=0, atol=1e-12)
    np.testing.assert_allclose(traj.qd, data[:, 1 + m.nq:1 + 2 * m.nq], rtol=0, atol=1e-11)
    # Energy conserved (frictionless, no efforts).
    E = traj.kinetic + traj.potential
    assert np.abs(E - E[0]).max() < 1e-7
    assert traj.position_drift.max() < 1e-9
    # Constant efforts as an array and as a function give the same motion.
    u = np.array([0.05])
    a = m.simulate(q0, qd0, 0.2, u)
    b = m.simulate(q0, qd0, 0.2, lambda t, q, qd: u)
    np.testing.assert_array_equal(a.q, b.q)
    assert a.input_work[-1] != 0
    # A run past its step budget stops, naming how far it came (efforts of 1e12 took millions of steps, silently).
    with pytest.raises(hybridyn.SimulationError, match=r"^simulate: 10 steps shorter than 1e-06 s \(1e-4 of max_step; "
                                                       r"max_steps 10\) by t = [0-9.e-]+ s of 0\.5 s"):
        m.simulate(q0, qd0, 0.5, efforts=np.array([1e12]), max_steps=10)
    # A state that is no motion of the four-bar is refused, not integrated.
    bent = q0.copy()
    bent[roles["loop_passive"][0]] += 0.1
    with pytest.raises(ValueError, match=r"^simulate: the initial state's q does not satisfy the constraints \(max \|Gamma\| = "
                                         r"[0-9.e+-]+, tolerance 1e-09\); assemble it first"):
        m.simulate(bent, qd0, 0.1)
    with pytest.raises(ValueError, match=r"^simulate: the initial state's qd violates the velocity constraints"):
        m.simulate(q0, np.ones(m.nq), 0.1)
    # A run without stabilization drifts; going on from its last sample needs allow_inconsistent.
    drifted = m.simulate(q0, qd0, 3.0, rtol=1e-6, atol=1e-6, stabilization="none")
    assert drifted.position_drift[-1] > 1e-9
    with pytest.raises(ValueError, match=r"allow_inconsistent=True\)$"):
        m.simulate(drifted.q[-1], drifted.qd[-1], 0.1, stabilization="none")
    on = m.simulate(drifted.q[-1], drifted.qd[-1], 0.1, stabilization="none", allow_inconsistent=True)
    np.testing.assert_array_equal(on.q[0], drifted.q[-1])


# ---- errors at the boundary ---------------------------------------------------------------------

def test_wrong_sizes_raise_value_error_saying_what_was_expected(prs3):
    q, qd, qdd = hybridyn.case_sample(prs3, "alpha", 30.0)
    with pytest.raises(ValueError) as e:
        prs3.inverse_dynamics(q[:-1], qd, qdd)
    assert str(e.value) == "q: expected a 1-D array of 12 values (nq), got an array of shape (11,)"
    with pytest.raises(ValueError, match=r"^qdd: expected a 1-D array of 12 values \(nq\), got an array of shape \(2, 6\)$"):
        prs3.inverse_dynamics(q, qd, qdd.reshape(2, 6))
    with pytest.raises(ValueError, match=r"^efforts: expected a 1-D array of 6 values \(nu\), got an array of shape \(5,\)$"):
        prs3.forward_dynamics(q, qd, np.zeros(5))
    with pytest.raises(ValueError, match=r"^actuated: expected a 1-D array of 6 values \(nu\), got an array of shape \(3,\)$"):
        prs3.forward_kinematics([0.06, 0.06, 0.06])
    Q = np.tile(q, (4, 1))
    with pytest.raises(ValueError, match=r"^QD: expected a 2-D array of shape \(4, 12\) \(nq per row\), got an array of shape \(3, 12\)$"):
        prs3.inverse_dynamics_batch(Q, Q[:3], Q)
    with pytest.raises(ValueError, match=r"^Q: expected a 2-D array of shape \(N, 12\) \(nq per row\), got an array of shape \(12,\)$"):
        prs3.inverse_dynamics_batch(q, qd, qdd)
    with pytest.raises(TypeError, match=r"^q: expected an array of float64"):
        prs3.mass_matrix("twelve numbers")


def test_nan_raises_value_error_naming_the_entry(prs3):
    q, qd, qdd = hybridyn.case_sample(prs3, "alpha", 30.0)
    bad = q.copy()
    bad[4] = math.nan
    with pytest.raises(ValueError) as e:
        prs3.inverse_dynamics(bad, qd, qdd)
    assert str(e.value) == f"q: expected finite values, got nan at q[4] ({prs3.coordinate_names[4]})"
    bad = qd.copy()
    bad[0] = math.inf
    with pytest.raises(ValueError, match=r"^qd: expected finite values, got inf at qd\[0\]"):
        prs3.velocity_product(q, bad)
    QD = np.tile(qd, (5, 1))
    QD[3, 7] = math.nan
    with pytest.raises(ValueError, match=rf"^QD: expected finite values, got nan at QD\[3, 7\] \({prs3.coordinate_names[7]}\)$"):
        prs3.inverse_dynamics_batch(np.tile(q, (5, 1)), QD, np.tile(qdd, (5, 1)))
    with pytest.raises(ValueError, match=r"^t: expected a finite number, got nan$"):
        hybridyn.case_sample(prs3, "alpha", math.nan)
    with pytest.raises(ValueError, match=r"unknown case study 'gamma' \(expected alpha or beta\)"):
        hybridyn.case_sample(prs3, "gamma", 1.0)


def test_a_state_that_is_no_motion_is_refused_unless_allowed(prs3):
    q, qd, qdd = hybridyn.case_sample(prs3, "alpha", 30.0)
    k = prs3.coordinate_roles()["loop_passive"][0]
    bad = qdd.copy()
    bad[k] += 1.0  # one passive acceleration alone: the loops' second derivative is no longer zero
    tail = r"; no motion of the mechanism has this state \(allow_inconsistent=True computes it anyway\)$"
    with pytest.raises(ValueError, match=r"^inverse_dynamics: qdd violates the acceleration constraints "
                                         r"\(max \|J qdd \+ Jdot qd\| = [0-9.e+-]+, tolerance [0-9.e+-]+\)" + tail):
        prs3.inverse_dynamics(q, qd, bad)
    # Allowed: the efforts and multipliers that balance tau at that state all the same.
    r = prs3.inverse_dynamics(q, qd, bad, allow_inconsistent=True)
    tau = prs3.inverse_dynamics_residual(q, qd, bad)
    B = np.zeros((prs3.nq, prs3.nu))
    B[prs3.actuated_coordinates, np.arange(prs3.nu)] = 1.0
    balance = prs3.constraint_jacobian(q).T @ r.multipliers + B @ r.efforts
    np.testing.assert_allclose(balance, tau, rtol=0, atol=1e-9 * np.abs(tau).max())
    # Rows: the lowest inconsistent one is named; allowed, each row is the per-sample result.
    Q, QD, QDD = np.tile(q, (4, 1)), np.tile(qd, (4, 1)), np.tile(qdd, (4, 1))
    QDD[2] = bad
    with pytest.raises(ValueError, match=r"^row 2: inverse_dynamics: qdd violates the acceleration constraints"):
        prs3.inverse_dynamics_batch(Q, QD, QDD)
    R = prs3.inverse_dynamics_batch(Q, QD, QDD, allow_inconsistent=True)
    np.testing.assert_array_equal(R.efforts[2], r.efforts)
    # Forward dynamics: q and qd.
    fast = qd.copy()
    fast[k] += 1.0
    with pytest.raises(ValueError, match=r"^forward_dynamics: qd violates the velocity constraints "
                                         r"\(max \|J qd\| = [0-9.e+-]+, tolerance [0-9.e+-]+\)" + tail):
        prs3.forward_dynamics(q, fast, r.efforts)
    moved = q.copy()
    moved[k] += 0.01
    with pytest.raises(ValueError, match=r"^forward_dynamics: q does not satisfy the constraints "
                                         r"\(max \|Gamma\| = [0-9.e+-]+, tolerance 1e-09\)" + tail):
        prs3.forward_dynamics(moved, qd, r.efforts)
    assert np.isfinite(prs3.forward_dynamics(q, fast, r.efforts, allow_inconsistent=True).qdd).all()


def test_bad_actuated_values_efforts_and_tolerances_are_named():
    m = hybridyn.Model("fivebar")
    name = m.coordinate_names[m.actuated_coordinates[1]]
    # Actuated values are coordinates: named as such, not by their efforts.
    with pytest.raises(ValueError) as e:
        m.forward_kinematics([0.1, math.nan])
    assert str(e.value) == f"actuated: expected finite values, got nan at actuated[1] ({name})"
    q0, qd0 = m.reference_pose, np.zeros(m.nq)
    with pytest.raises(ValueError) as e:
        m.simulate(q0, qd0, 0.01, lambda t, q, qd: [0.0, math.nan])
    assert str(e.value) == (f"efforts: expected finite values, got nan at efforts[1] ({m.effort_names[1]})"
                            ", returned by efforts(t, q, qd) at t = 0 s")
    # The library's rule for the integrator's tolerances (a relative one of 1 or more controls nothing).
    with pytest.raises(ValueError, match=r"^simulate: the error tolerances must be relative in \[0, 1\) and absolute "
                                         r"finite and >= 0, not both 0, got relative 1, absolute 1e-10$"):
        m.simulate(q0, qd0, 0.01, rtol=1)
    with pytest.raises(ValueError, match=r"not both 0, got relative nan, absolute 1e-10$"):
        m.simulate(q0, qd0, 0.01, rtol=math.nan)
    with pytest.raises(TypeError, match=r", returned by efforts\(t, q, qd\) at t = 0 s$"):
        m.simulate(q0, qd0, 0.01, lambda t, q, qd: "two numbers")


def test_singular_configuration_error_carries_the_cpp_message(prs3):
    path = lambda t: hybridyn.case_sample(prs3, "alpha", t)[0]
    points = prs3.locate_path_singularities(path, 0.0, 90.0, 0.5)
    forward = [p for p in points if p.kind.startswith("forward")]
    assert forward, [p.kind for p in points]
    assert len(points) == len(points.points) and points[0].t == points.points[0].t
    assert [p.t for p in points[-2:]] == [p.t for p in points.points[-2:]]
    assert repr(points) == f"PathSingularities({len(points)} points, reached=90)"
    assert all(p.t_low <= p.t <= p.t_high and p.t_high - p.t_low <= 1e-10 for p in points)
    with pytest.raises(ValueError, match=r"^locate_path_singularities: \(t1 - t0\) / dt = 9e\+13 steps, more than "
                                         r"1e\+07; expected a larger step$"):
        prs3.locate_path_singularities(path, 0.0, 90.0, 1e-12)
    assert points.reached == 90.0 and points.stopped == ""
    # The smallest ratio is the one of a pose the walk visited.
    assert points.smallest_forward_ratio <= forward[0].measures.forward.ratio
    assert prs3.singularity_measures(path(points.smallest_forward_t)).forward.ratio == points.smallest_forward_ratio

    # A path leaving the workspace: what was found is kept, and why the walk stopped is said.
    def leaving(s):
        if s > 60.0:
            raise hybridyn.KinematicsError("no pose beyond 60")
        return path(s)
    cut = prs3.locate_path_singularities(leaving, 0.0, 90.0, 0.5)
    assert cut.reached == 60.0 and cut.stopped == "no pose beyond 60"
    assert [p.t for p in cut] == [p.t for p in points if p.t <= 60.0]
    assert not any(p.end for p in cut)  # J_p regular at the last pose: not a point that ends the path
    t = forward[0].t
    q, qd, qdd = hybridyn.case_sample(prs3, "alpha", t)
    with pytest.raises(hybridyn.SingularConfigurationError) as e:
        prs3.inverse_dynamics(q, qd, qdd)
    assert isinstance(e.value, RuntimeError)
    assert e.value.condition > 1e10
    # The same refusal from the command line at the same time: the same message.
    _, err = run_cli("id", "--case", "alpha", "--time", repr(t), expect_ok=False)
    assert str(e.value) == cli_error_message(err)
    # In a batch: the same type, the row named.
    Q = np.array([hybridyn.case_sample(prs3, "alpha", s)[k] for k in range(3) for s in (t - 1, t)]).reshape(3, 2, -1)
    with pytest.raises(hybridyn.SingularConfigurationError, match=r"^row 1: inverse dynamics: singular configuration"):
        prs3.inverse_dynamics_batch(Q[0], Q[1], Q[2])


def test_a_fixed_seed_path_jumps_and_the_jumps_are_no_singular_points():
    # The five-bar's crank turned a revolution, each pose assembled from the
    # reference pose: where the seed's basin changes, the pose jumps to another
    # working mode and det J_p, det J_a change sign across the jump.
    fb = hybridyn.Model("fivebar")
    q0 = fb.reference_pose
    path = lambda t: fb.forward_kinematics([q0[0] + t, q0[1]], seed=q0)  # one solve from q0 (no seed: followed)
    r = fb.locate_path_singularities(path, 0.0, 6.28, 0.01)
    assert len(r) == 0 and r.stopped == ""
    assert len(r.discontinuities) == 4  # two jumps, both determinants changing sign across each
    assert r.reached == 6.28
    assert repr(r).startswith(f"PathSingularities(0 points, {len(r.discontinuities)} discontinuities, reached=6.28")
    for d in r.discontinuities:
        assert d.step_low <= d.t_low <= d.t_high < d.t_low + 1e-7 and d.t_high <= d.step_high <= d.step_low + 0.01 + 1e-12
        m = re.fullmatch(r"PathDiscontinuity\(t_low=(\S+), t_high=(\S+), kind='(.+)', coordinate=(\d), jump=(\S+)\)", repr(d))
        assert m and float(m[1]) == d.t_low and float(m[2]) == d.t_high and m[3] == d.kind
        assert int(m[4]) == d.coordinate and float(m[5]) == d.jump
        assert d.kind in ("forward (type II)", "inverse (type I)")
        change = np.remainder(d.q_high - d.q_low + np.pi, 2 * np.pi) - np.pi  # every fivebar coordinate is an angle
        assert d.coordinate == int(np.argmax(np.abs(change))) and d.jump == pytest.approx(abs(change[d.coordinate]))
        assert d.jump > 0.5
        for q, t in ((d.q_low, d.t_low), (d.q_high, d.t_high)):
            assert np.allclose(q, path(t), atol=1e-12)
            s = fb.singularity_measures(q)
            assert s.forward.ratio > 0.1 and s.inverse.ratio > 0.1
    # A gap of 1e-3 round each jump: the points are only bracketed, with the
    # clearance (the smaller ratio at the bracket's ends) of a jump.
    def gapped(t):
        if any(abs(t - d.t_low) < 1e-3 for d in r.discontinuities):
            raise hybridyn.KinematicsError("a gap at the jump")
        return path(t)
    g = fb.locate_path_singularities(gapped, 0.0, 6.28, 0.01)
    assert len(g) == 4 and all(p.t_high - p.t_low > 1e-3 and p.gap and p.clearance >= 1e-2 and p.jump == 0 for p in g)
    # A path whose poses do not close the loops is refused, naming the first such t.
    with pytest.raises(ValueError, match=r"^locate_path_singularities: path\(0\.1\) is not an assembled pose "
                                         r"\(max \|Gamma\| = 0\.0692[0-9]*, tolerance 1e-09\); expected poses that close the loops$"):
        fb.locate_path_singularities(lambda t: q0 + t, 0.0, 1.0, 0.1)
    # Seeded from the previous pose instead (continuation): the same crank
    # motion crosses no sign change at all.
    last = [q0]
    def continued(t):
        last[0] = fb.forward_kinematics([q0[0] + t, q0[1]], seed=last[0])
        return last[0]
    c = fb.locate_path_singularities(continued, 0.0, 6.28, 0.005)
    assert len(c) == 0 and len(c.discontinuities) == 0


@pytest.mark.skipif(not have_generator(), reason="the models are files compiled on first use (needs hybridyn-gen)")
def test_the_outputs_inverse_points_are_where_the_tool_stands_still():
    # The five-bar with its end point P as the tool (tests/data/fivebar_tool.yaml),
    # the crank theta1 turning at pi rad/s from the reference pose, theta2 held:
    # P stands still while theta1 moves where leg 1 is in line, P = A1 + r u(theta1)
    # with r = l1 + l2 (stretched) or l1 - l2 (folded), and P on its circle of
    # radius l2 about B2. Solved here from that geometry alone.
    fb = hybridyn.Model.from_file(str(SOURCE_DIR / "tests" / "data" / "fivebar_tool.yaml"))
    d, l1, l2 = fb.parameter("d"), fb.parameter("l1"), fb.parameter("l2")
    q0 = fb.reference_pose
    last = [q0]
    def path(t):
        last[0] = fb.forward_kinematics([q0[0] + np.pi * t, q0[1]], seed=last[0])
        return last[0]
    r = fb.locate_path_singularities(path, 0.0, 2.0, 0.01, tool_position_only=True)
    assert r.inverse_from_output and r.output_nullity == 0 and r.stopped == ""
    A1 = np.array([-d / 2, 0.0])
    B2 = np.array([d / 2, 0.0]) + l1 * np.array([np.cos(q0[1]), np.sin(q0[1])])
    c = A1 - B2
    def followed(t):  # the path's pose at t, followed from q0 in small steps
        q = q0
        for k in range(1, 401):
            q = fb.forward_kinematics([q0[0] + np.pi * t * k / 400, q0[1]], seed=q)
        return q
    p1 = list(fb.point_names).index("P1")
    roots = []
    for radius in (l1 + l2, l1 - l2):
        x = (l2 ** 2 - c @ c - radius ** 2) / (2 * radius * np.linalg.norm(c))
        for sign in (1, -1):
            theta = np.arctan2(c[1], c[0]) + sign * np.arccos(x)
            t = np.remainder(theta - q0[0], 2 * np.pi) / np.pi
            P = A1 + radius * np.array([np.cos(theta), np.sin(theta)])
            if np.linalg.norm(fb.points(followed(t))[p1, :2] - P) < 1e-6:  # on the path's assembly branch
                roots.append(t)
    assert len(roots) == 2
    assert [p.kind for p in r] == ["inverse (type I)"] * 2
    assert [p.t for p in r] == pytest.approx(sorted(roots), abs=1e-8)
    for p in r:
        assert abs(np.sin(p.q[2])) < 1e-7  # phi1, leg 1's elbow: 0 or pi
        assert p.measures.output.ratio < 1e-6 and p.measures.output.motor_share > 0.5
    # With the tool's turn an output too, P still with the distal link turning
    # is no standstill: no point.
    last[0] = q0
    pose = fb.locate_path_singularities(path, 0.0, 2.0, 0.01)
    assert pose.inverse_from_output and len(pose) == 0 and pose.smallest_output_ratio > 1e-2

    # The 3-RRR with a wrist (tests/data/rrr3_wrist.yaml): theta1 turned through
    # -pi/2 at t = 0.37, theta2 and theta3 at the platform pose (0, -0.2, 0),
    # where leg 1 is stretched (|A1 C1| = 0.6 = l1 + l2). The planar tool
    # leaves one generic null direction (the wrist against the platform's turn).
    w = hybridyn.Model.from_file(str(SOURCE_DIR / "tests" / "data" / "rrr3_wrist.yaml"))
    rows = np.loadtxt(SOURCE_DIR / "tests" / "data" / "rrr3_wrist_stretched_leg.csv", delimiter=",", skiprows=1)
    seed = [w.forward_kinematics(rows[0, 1:])]
    def leg(t):
        seed[0] = w.forward_kinematics([-np.pi / 2 + 0.5 * (t - 0.37), *rows[0, 2:]], seed=seed[0])
        return seed[0]
    s = w.locate_path_singularities(leg, 0.0, 1.0, 0.01)
    assert s.inverse_from_output and s.output_nullity == 1
    assert len(s) == 1 and s[0].kind == "inverse (type I)" and s[0].t == pytest.approx(0.37, abs=1e-9)
    names = list(w.coordinate_names)
    q = s[0].q
    assert abs(q[names.index("psi1")]) < 1e-8
    assert q[:3] == pytest.approx([0.0, -0.2, 0.0], abs=1e-9)
    assert w.singularity_measures(q).output.available is False  # not asked for
    assert w.singularity_measures(q, output_nullity=1).output.ratio < 1e-6


def test_the_3prs_rrp_tool_is_singular_with_its_sliders_level(prs3):
    # MODEL.md: at the home pose the hybrid inverse kinematics is singular. So
    # is every pose with the sliders level: the platform can tilt about theta14's
    # (horizontal) axis while theta14 turns back. Sliders apart: regular.
    rng = np.random.default_rng(3)
    level, apart = [], []
    for _ in range(20):
        d = 0.064082 + 0.03 * rng.uniform(-1, 1)
        arm = [rng.uniform(-1.5, 1.5), rng.uniform(-0.8, 0.8), rng.uniform(0, 0.05)]
        q = prs3.forward_kinematics([d, d, d, *arm])
        level.append(prs3.singularity_measures(q, output_nullity=0).output.ratio)
        q = prs3.forward_kinematics([*(d + 0.01 * rng.uniform(-1, 1, 3)), *arm])
        apart.append(prs3.singularity_measures(q, output_nullity=0).output.ratio)
    assert max(level) < 1e-16
    assert 1.6e-4 < min(apart) and max(apart) < 4.0e-3  # the README's range
    assert prs3.output_generic_nullity(prs3.reference_pose) == 0
    # At theta13 = 0.5, theta14 = 0.3, level: the null motion turns theta14 back
    # against the platform's tilt (d alpha, d beta about theta14's axis), theta13 still.
    q = prs3.forward_kinematics([0.064082] * 3 + [0.5, 0.3, 0.0])
    v = np.linalg.svd(np.vstack([prs3.constraint_jacobian(q), prs3.frame_jacobians(q)[0:6]]))[2][-1]
    names = list(prs3.coordinate_names)
    alpha, beta, t13, t14 = (v[names.index(n)] for n in ("alpha", "beta", "theta13", "theta14"))
    assert abs(t13) < 1e-9 and abs(t14) > 0.1
    assert np.hypot(alpha, beta) == pytest.approx(abs(t14), rel=1e-6)
    assert beta / alpha == pytest.approx(-np.tan(0.5), rel=1e-6)  # the tilt axis turned by theta13
    # Level for the first half of a path, the sliders apart after: one singular
    # stretch, not a point at each rounding-noise minimum inside it.
    last = [prs3.reference_pose]
    def level_then_apart(t):
        d = 0.064082 + 0.02 * t
        apart = 0.02 * max(0.0, t - 0.5) ** 2
        last[0] = prs3.forward_kinematics([d + apart, d, d - apart, 0.3 * t, 0.5 * t - 0.1, 0.001 * t], seed=last[0])
        return last[0]
    r = prs3.locate_path_singularities(level_then_apart, 0.0, 0.6, 0.01)  # (it crosses one at t = 0.6206)
    assert r.inverse_from_output and r.output_nullity == 0
    assert len(r) == 0
    assert len(r.output_singular_stretches) == 1
    t_from, t_to, steps = r.output_singular_stretches[0]
    assert t_from == 0 and 0.49 <= t_to <= 0.51 and steps >= 49


def test_kinematics_error_carries_the_cpp_message(prs3):
    a = [3.0, 3.0, 3.0, 0.0, 0.0, 0.0]
    with pytest.raises(hybridyn.KinematicsError) as e:
        prs3.forward_kinematics(a)
    assert isinstance(e.value, RuntimeError)
    _, err = run_cli("fk", "--actuated", ",".join(map(repr, a)), expect_ok=False)
    assert str(e.value) == cli_error_message(err)
    assert "did not converge" in str(e.value)


# ---- parameters ---------------------------------------------------------------------------------

def test_parameter_change_is_a_copy_and_matches_the_command_line(prs3):
    a6 = prs3.parameter("a6")
    m2 = prs3.with_parameter("a6", a6 * 1.05)
    assert prs3.parameter("a6") == a6 and m2.parameter("a6") == a6 * 1.05
    q, qd, qdd = hybridyn.case_sample(m2, "alpha", 30.0)
    r2 = m2.inverse_dynamics(q, qd, qdd)
    out = cli_json("id", "--set", f"a6={a6 * 1.05!r}", "--state", state_argument(q, qd, qdd))
    np.testing.assert_allclose(r2.efforts, named_values(out["efforts"], m2.effort_names), rtol=1e-12, atol=1e-12)
    r1 = prs3.inverse_dynamics(*hybridyn.case_sample(prs3, "alpha", 30.0))
    assert np.abs(r2.efforts - r1.efforts).max() > 1e-3  # the longer rods change the forces
    with pytest.raises(ValueError, match=r"parameter a6 = 0: constraint 'rod_length1' needs a distance > 0 \(got 0\)"):
        prs3.with_parameter("a6", 0.0)
    with pytest.raises(ValueError, match=r"unknown parameter 'a7'"):
        prs3.with_parameter("a7", 1.0)
    both = prs3.with_parameters({"a6": a6 * 1.05, "m3": prs3.parameter("m3") * 2})
    assert both.parameter("m3") == prs3.parameter("m3") * 2


# ---- a model file compiled at run time ----------------------------------------------------------

@pytest.mark.skipif(not have_generator(), reason="no hybridyn-gen in this build (HYBRIDYN_GENERATOR=OFF)")
def test_model_file_compiled_at_run_time(tmp_path):
    text = (SOURCE_DIR / "models" / "fourbar.yaml").read_text()
    changed = text.replace("l2: {value: 0.35,", "l2: {value: 0.36,").replace("m2: {value: 1.0,", "m2: {value: 1.2,")
    assert changed.count("0.36") == 1 and changed != text
    path = tmp_path / "my_fourbar.yaml"
    path.write_text(changed)
    m = hybridyn.Model.from_file(str(path))
    assert m.file == str(path) and m.parameter("l2") == 0.36 and m.parameter("m2") == 1.2
    # The same robot as the shipped model with those two parameters changed (no regeneration).
    ref = hybridyn.Model("fourbar").with_parameters({"l2": 0.36, "m2": 1.2})
    q = m.forward_kinematics([1.2], seed=ref.reference_pose)
    q_ref = ref.forward_kinematics([1.2], seed=ref.reference_pose)
    np.testing.assert_allclose(q, q_ref, atol=1e-12)
    qd = m.consistent_rates(q, np.array([2.0, 0, 0]))
    qdd = m.consistent_accelerations(q, qd, np.array([1.0, 0, 0]))
    np.testing.assert_allclose(m.inverse_dynamics(q, qd, qdd).efforts, ref.inverse_dynamics(q, qd, qdd).efforts,
                               rtol=1e-10, atol=1e-12)
    # The command line loads the same file (the cache shared) and agrees.
    out = cli_json("id", "--model", path, "--state", state_argument(q, qd, qdd))
    np.testing.assert_allclose(m.inverse_dynamics(q, qd, qdd).efforts, named_values(out["efforts"], m.effort_names),
                               rtol=1e-12, atol=1e-12)
    # A second file of the same model name in the same process keeps its own values
    # (each cached library's symbols are its own).
    other = tmp_path / "other_fourbar.yaml"
    other.write_text(text.replace("l2: {value: 0.35,", "l2: {value: 0.37,"))
    assert hybridyn.Model.from_file(str(other)).parameter("l2") == 0.37
    assert m.parameter("l2") == 0.36 and hybridyn.Model("fourbar").parameter("l2") == 0.35
    # Model(path) resolves a file as the command line does.
    assert hybridyn.Model(str(path)).parameter("l2") == 0.36
    broken = tmp_path / "broken.yaml"
    broken.write_text("format: hybridyn-model 1\nname: broken\nparameters: [1, 2]\n")
    with pytest.raises(RuntimeError, match=r"broken.yaml:1:1: missing required key 'bodies'"):
        hybridyn.Model.from_file(str(broken))
    with pytest.raises(RuntimeError, match=r"/nonexistent/robot.yaml: no such model file"):
        hybridyn.Model.from_file("/nonexistent/robot.yaml")
    with pytest.raises(RuntimeError, match=r"^expected the path of a model file \(ROBOT.yaml or ROBOT.urdf\), got an empty one$"):
        hybridyn.Model.from_file("")
    # A compiler or a generator that fails without a word is named with its exit status
    # (the message was "compiling the generated code failed:" and nothing after it).
    fresh = tmp_path / "fresh_fourbar.yaml"
    fresh.write_text(text.replace("l2: {value: 0.35,", "l2: {value: 0.38,"))
    with pytest.raises(RuntimeError, match=r"fresh_fourbar.yaml: compiling the generated code failed: the compiler "
                                           r"/bin/false exited with status 1 and printed nothing$"):
        hybridyn.Model.from_file(str(fresh), compiler="/bin/false")
    with pytest.raises(RuntimeError, match=r"fresh_fourbar.yaml: the generator /bin/false exited with status 1 and "
                                           r"printed nothing$"):
        hybridyn.Model.from_file(str(fresh), generator="/bin/false")


# ---- a URDF with its closure file ----------------------------------------------------------------

URDF_DIR = SOURCE_DIR / "tests" / "data" / "urdf"


@pytest.mark.skipif(not have_urdf(), reason="no URDF import in this build (hybridyn-gen without urdfdom)")
def test_a_bare_urdf_from_file_with_its_closures():
    m = hybridyn.Model.from_file(str(URDF_DIR / "fivebar.urdf"), closures=str(URDF_DIR / "fivebar_3d.yaml"))
    assert (m.nq, m.nc, m.nu) == (4, 2, 2)
    assert m.coordinate_names == ["theta1", "theta2", "phi1", "phi2"]
    # Gravity along the URDF default -z, normal to the linkage's plane: the dynamics of the native
    # five-bar without gravity, at the same consistent state.
    native = hybridyn.Model("fivebar").with_parameter("g", 0.0)
    q = m.reference_pose
    assert np.max(np.abs(native.constraints(q))) < 1e-12
    qd = m.consistent_rates(q, np.array([1.1, -0.6, 0, 0]))
    qdd = m.consistent_accelerations(q, qd, np.array([0.4, 2.0, 0, 0]))
    r = m.inverse_dynamics(q, qd, qdd)
    np.testing.assert_allclose(r.efforts, native.inverse_dynamics(q, qd, qdd).efforts, rtol=1e-10, atol=1e-12)
    assert r.passive_modes.shape == (4, 0)  # two motors for mobility two
    # The command line on the same files agrees.
    out = cli_json("id", "--model", URDF_DIR / "fivebar.urdf", "--closures", URDF_DIR / "fivebar_3d.yaml",
                   "--state", state_argument(q, qd, qdd))
    np.testing.assert_allclose(r.efforts, named_values(out["efforts"], m.effort_names), rtol=1e-12, atol=1e-12)
    # The URDF's <limit>s: revolute joints bounded, continuous ones not.
    lim = m.coordinate_limits
    assert lim["theta1"] == {"lower": -3.14159, "upper": 3.14159, "velocity": 5.0, "effort": 10.0}
    assert lim["phi1"] == {"lower": -math.inf, "upper": math.inf, "velocity": math.inf, "effort": math.inf}


@pytest.mark.skipif(not have_urdf(), reason="no URDF import in this build (hybridyn-gen without urdfdom)")
def test_urdf_closures_are_required_and_only_for_a_urdf():
    with pytest.raises(RuntimeError, match=r"fivebar.urdf: a URDF needs its closure file"):
        hybridyn.Model.from_file(str(URDF_DIR / "fivebar.urdf"))
    with pytest.raises(RuntimeError, match=r"fivebar.yaml: --closures goes with a URDF file"):
        hybridyn.Model.from_file(str(SOURCE_DIR / "models" / "fivebar.yaml"), closures=str(URDF_DIR / "fivebar_3d.yaml"))
    with pytest.raises(RuntimeError, match=r"bad_unknown_frame.yaml: closed_loop\[0\]: unknown frame 'tip3'"):
        hybridyn.Model.from_file(str(URDF_DIR / "fivebar.urdf"), closures=str(URDF_DIR / "bad_unknown_frame.yaml"))


@pytest.mark.skipif(not have_urdf(), reason="no URDF import in this build (hybridyn-gen without urdfdom)")
def test_pickle_of_a_bare_urdf_carries_its_closures(tmp_path):
    urdf, closures = tmp_path / "five.urdf", tmp_path / "five_closures.yaml"
    shutil.copy(URDF_DIR / "fivebar.urdf", urdf)
    shutil.copy(URDF_DIR / "fivebar_3d.yaml", closures)
    m = hybridyn.Model.from_file(str(urdf), closures=str(closures))
    data = pickle.dumps(m)
    urdf.unlink()  # as on another machine: the pickle carries both files' text
    closures.unlink()
    back = pickle.loads(data)
    assert back.file == str(urdf) and (back.nq, back.nc, back.nu) == (4, 2, 2)
    np.testing.assert_array_equal(back.reference_pose, m.reference_pose)


@pytest.mark.skipif(not have_urdf(), reason="no URDF import in this build (hybridyn-gen without urdfdom)")
def test_inverse_dynamics_names_the_passive_modes_of_an_under_actuated_import():
    # The pin five-bar closed '3d': its massless end pivot phi3 turns freely, 2 motors for mobility 3.
    m = hybridyn.Model.from_file(str(URDF_DIR / "fivebar_pin_3d_model.yaml"))
    q = m.reference_pose
    qd = m.consistent_rates(q, np.array([0.5, -0.3, 0, 0, 0]))
    qdd = m.consistent_accelerations(q, qd, np.zeros(5))
    r = m.inverse_dynamics(q, qd, qdd)
    np.testing.assert_array_equal(r.passive_modes, np.array([[0.0], [0.0], [0.0], [0.0], [1.0]]))


@pytest.mark.skipif(not have_urdf(), reason="no URDF import in this build (hybridyn-gen without urdfdom)")
def test_a_spatial_urdf_with_a_passive_spin_holds_still_and_refuses_a_spin_no_torque_gives():
    # The RSSR: balls as three revolutes through massless links, the rod spinning between them,
    # its zero pose assembled onto the closure; one motor for mobility 2.
    m = hybridyn.Model.from_file(str(URDF_DIR / "rssr.urdf"), closures=str(URDF_DIR / "rssr_6d.yaml"))
    assert (m.nq, m.nc, m.nu) == (8, 6, 1)
    q, zero = m.reference_pose, np.zeros(8)
    r = m.inverse_dynamics(q, zero, zero)
    assert r.passive_modes.shape == (8, 1) and r.passive_modes[0, 0] == 0.0
    v = r.passive_modes[:, 0]
    assert np.max(np.abs(m.constraint_jacobian(q) @ v)) < 1e-12
    # The holding torque is the native RSSR's (the rod a distance, no spin) at the same crank and rocker.
    native = hybridyn.Model.from_file(str(URDF_DIR / "rssr_native.yaml"))
    qn = q[[0, 4]]
    assert np.max(np.abs(native.constraints(qn))) < 1e-12
    np.testing.assert_allclose(r.efforts, native.inverse_dynamics(qn, np.zeros(2), np.zeros(2)).efforts, rtol=1e-10)
    # A spin acceleration at rest: on the constraints, but no torque gives it.
    with pytest.raises(hybridyn.InconsistentMotionError, match=r"not consistent with the dynamics of the passive modes"
                       r".*the passive modes \(motions with every motor still\): mode 1: "):
        m.inverse_dynamics(q, zero, v)


# ---- pickling -----------------------------------------------------------------------------------

def largest_slider_force(args):
    """Largest |slider force| over part of the alpha sweep for one model (a worker of the pool)."""
    m, times = args
    Q, QD, QDD = (np.array(x) for x in zip(*(hybridyn.case_sample(m, "alpha", t) for t in times)))
    return float(np.abs(m.inverse_dynamics_batch(Q, QD, QDD).efforts[:, :3]).max())


def test_pickle_keeps_the_model_and_its_parameters(prs3):
    m2 = prs3.with_parameter("a6", 0.57).with_parameter("m3", 3.0)
    back = pickle.loads(pickle.dumps(m2))
    assert back.parameters == m2.parameters and back.name == m2.name and back.file is None
    np.testing.assert_array_equal(back.reference_pose, m2.reference_pose)
    state = hybridyn.case_sample(m2, "alpha", 30.0)
    np.testing.assert_array_equal(back.inverse_dynamics(*state).efforts, m2.inverse_dynamics(*state).efforts)
    assert pickle.loads(pickle.dumps(prs3)).parameters == prs3.parameters


@pytest.mark.skipif(not have_generator(), reason="no hybridyn-gen in this build (HYBRIDYN_GENERATOR=OFF)")
def test_pickle_of_a_model_file_survives_the_files_removal(tmp_path):
    path = tmp_path / "fivebar_copy.yaml"
    shutil.copy(SOURCE_DIR / "models" / "fivebar.yaml", path)
    m = hybridyn.Model.from_file(str(path)).with_parameter(hybridyn.Model("fivebar").parameter_names[0], 0.21)
    data = pickle.dumps(m)
    path.unlink()  # as on another machine: the pickle carries the file's text
    back = pickle.loads(data)
    assert back.parameters == m.parameters and back.file == str(path)
    np.testing.assert_array_equal(back.reference_pose, m.reference_pose)


def test_multiprocessing_map_over_models(prs3):
    times = np.linspace(0, 40, 9)
    jobs = [(prs3.with_parameter("a6", a6), times) for a6 in (0.53, 0.55, 0.57)]
    serial = [largest_slider_force(j) for j in jobs]
    with multiprocessing.get_context("fork").Pool(2) as pool:
        parallel = pool.map(largest_slider_force, jobs)  # models pickled to the workers
    assert parallel == serial
    assert len(set(serial)) == 3


def batch_sweep_in_forked_child(args):
    m, Q, QD, QDD, expected = args
    for threads in (2, 3, 4, 5, 6, 7, 2):  # reuses the parent's count, then evicts its pool
        R = m.inverse_dynamics_batch(Q, QD, QDD, threads=threads)
        assert np.array_equal(R.efforts.view(np.uint64), expected.view(np.uint64)), threads
    return True


def test_batches_on_threads_work_in_a_forked_child(prs3):
    # The parent's pools have no threads in a child of fork(): the child
    # starts its own (before, it waited forever on an inherited pool).
    states = [hybridyn.case_sample(prs3, "alpha", t) for t in np.linspace(0.5, 45, 20)]
    Q, QD, QDD = (np.array([s[k] for s in states]) for k in range(3))
    expected = prs3.inverse_dynamics_batch(Q, QD, QDD, threads=2).efforts
    with multiprocessing.get_context("fork").Pool(1) as pool:
        result = pool.map_async(batch_sweep_in_forked_child, [(prs3, Q, QD, QDD, expected)])
        assert result.get(timeout=120) == [True]


# ---- documentation ------------------------------------------------------------------------------

def test_docstrings_say_units_and_shapes():
    doc = hybridyn.Model.inverse_dynamics.__doc__
    for words in ("(nq,)", "(nu,)", "(nc,)", "N or N m", "m/s", "rad"):
        assert words in doc, words
    assert "(N, nq)" in hybridyn.Model.inverse_dynamics_batch.__doc__
    for name in dir(hybridyn.Model):
        if not name.startswith("_"):
            assert getattr(hybridyn.Model, name).__doc__, name
    for name in ("case_sample", "shipped_models"):
        assert getattr(hybridyn, name).__doc__
    assert issubclass(hybridyn.SingularConfigurationError, RuntimeError)
    assert issubclass(hybridyn.KinematicsError, RuntimeError)


@pytest.mark.skipif(not have_generator(), reason="the sample loads a model file (needs hybridyn-gen)")
def test_readme_sample(monkeypatch):
    """The README's Python sample runs as printed (from the source folder), and says what it says."""
    text = (SOURCE_DIR / "README.md").read_text()
    sample = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    monkeypatch.chdir(SOURCE_DIR)
    scope = {}
    exec(compile(sample, "README.md", "exec"), scope)
    np.testing.assert_allclose(scope["f"].qdd, scope["qdd"], rtol=1e-8, atol=1e-8)
    assert scope["R"].efforts.shape == (1000, scope["m"].nu)
    np.testing.assert_array_equal(scope["R0"].efforts, scope["R"].efforts)
    assert scope["traj"].q.shape == (len(scope["traj"].t), scope["my"].nq)
    assert scope["m"].parameter("a6") != scope["longer"].parameter("a6")


@pytest.mark.skipif(have_generator(), reason="this build has hybridyn-gen")
def test_from_file_without_a_generator_says_what_is_missing(monkeypatch):
    """A build without the generator (scripts/no_generator.sh): shipped models work, a model file cannot be compiled."""
    if shutil.which("hybridyn-gen", path="/usr/bin:/bin"):
        pytest.skip("a hybridyn-gen is installed in /usr/bin")
    monkeypatch.setenv("PATH", "/usr/bin:/bin")
    monkeypatch.delenv("HYBRIDYN_GEN", raising=False)
    with pytest.raises(RuntimeError, match=r"^hybridyn-gen is not installed \(it needs GiNaC: apt-get install libginac-dev"):
        hybridyn.Model.from_file(str(SOURCE_DIR / "models" / "fivebar.yaml"))
    assert hybridyn.Model("fivebar").nq > 0


def test_the_fivebars_type_ii_singularity_is_refused_by_inverse_dynamics():
    # theta1 = pi, theta2 = 0: the loop's x constraint no longer sees the
    # passive coordinates; kappa_1 of J_p in the model's units says so
    # (equilibrated alone it read about 4, and multipliers of 3e16 came back).
    m = hybridyn.Model("fivebar")
    q = np.array([np.pi, 0.0, -np.pi, np.pi])
    zero = np.zeros(4)
    with pytest.raises(hybridyn.SingularConfigurationError) as e:
        m.inverse_dynamics(q, zero, zero)
    assert e.value.condition > 1e15
    assert "singular configuration" in str(e.value)
    with pytest.raises(hybridyn.SingularConfigurationError):
        m.inverse_dynamics_batch(np.array([q, q]), np.zeros((2, 4)), np.zeros((2, 4)))
    # Near it the condition grows as 1 / distance.
    d = 1e-4
    near = np.asarray(m.forward_kinematics(np.array([np.pi - d, d]), seed=q))
    r = m.inverse_dynamics(near, zero, zero)
    assert 0.5 / d < r.condition < 5 / d



def test_simulate_with_constant_efforts_stops_on_ctrl_c():
    # No Python code runs in that simulation; Ctrl-C is looked at every 1000
    # right-hand sides. Efforts of 1e6 N m make it stiff: it would run for
    # hours.
    import signal
    import threading
    import time
    fb = hybridyn.Model("fivebar")
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            fb.simulate(fb.reference_pose, np.zeros(fb.nq), 50.0, efforts=np.array([1e6, 0.0]), max_steps=10**15)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 5.0


def test_batches_take_a_time_per_row():
    # The four-bar's crank drive Ta sin(w t): rows at their own times are the
    # single calls at those times, bit for bit; a number is every row's time.
    m = hybridyn.Model("fourbar_spring").with_parameter("Ta", 0.3)
    q = m.reference_pose
    ts = np.array([0.0, 0.0, 0.4, 0.9, 1.3])
    Q = np.tile(q, (len(ts), 1))
    Z = np.zeros_like(Q)
    R = m.inverse_dynamics_batch(Q, Z, Z, time=ts, threads=2)
    single = np.array([m.inverse_dynamics(q, Z[0], Z[0], time=t).efforts for t in ts])
    np.testing.assert_array_equal(R.efforts, single)
    assert abs(R.efforts[2, 0] - R.efforts[0, 0]) > 0.1
    F = m.forward_dynamics_batch(Q, Z, R.efforts, time=ts)
    np.testing.assert_array_equal(F.qdd, np.array([m.forward_dynamics(q, Z[0], R.efforts[i], time=t).qdd
                                                   for i, t in enumerate(ts)]))
    np.testing.assert_array_equal(m.inverse_dynamics_batch(Q, Z, Z, time=0.4).efforts,
                                  np.tile(m.inverse_dynamics(q, Z[0], Z[0], time=0.4).efforts, (len(ts), 1)))
    with pytest.raises(ValueError, match=r"^time: expected a 1-D array of 5 values \(N: one per row, or a number for "
                                         r"every row\), got an array of shape \(3,\)$"):
        m.inverse_dynamics_batch(Q, Z, Z, time=np.zeros(3))
    with pytest.raises(ValueError, match=r"^time: expected finite values, got nan at time\[1\]$"):
        m.forward_dynamics_batch(Q, Z, R.efforts, time=np.array([0, np.nan, 0, 0, 0]))
