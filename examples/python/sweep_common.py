"""What both examples share: the alpha case study of the 3PRS-RRP model up
to just before its first forward (type II) singularity, with the slider
forces of every sample from one batch call."""
import numpy as np

import hybridyn


def alpha_sweep(model, step_deg=0.5, margin_deg=0.5, end_deg=None):
    """Times (s; the angle alpha in deg at 1 deg/s), efforts (N, nu) and the
    first forward singularity (deg, or None) of the alpha sweep, from 0 to
    end_deg, at most margin_deg before that singularity (or to 90 deg, or
    where the leg kinematics stop)."""
    path = lambda t: hybridyn.case_sample(model, "alpha", t)[0]
    singular = [p.t for p in model.locate_path_singularities(path, 0.0, 90.0, step_deg)
                if p.kind.startswith("forward")]
    end = singular[0] - margin_deg if singular else 90.0
    if end_deg is not None:
        end = min(end, end_deg + 0.5 * step_deg)
    times, states = [], []
    for t in np.arange(0.0, end, step_deg):
        try:
            states.append(hybridyn.case_sample(model, "alpha", t))
        except hybridyn.KinematicsError:
            break  # a leg cannot reach: the sweep ends there
        times.append(t)
    Q, QD, QDD = (np.array(x) for x in zip(*states))
    return np.array(times), model.inverse_dynamics_batch(Q, QD, QDD).efforts, (singular[0] if singular else None)
