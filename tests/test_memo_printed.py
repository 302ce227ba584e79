"""Shape checks for derive.memo_printed (the memo as printed; no correctness checks)."""
import sympy as sp

from symtop_gen.derive import memo_printed, symbols as S
from symtop_gen.derive.memo_printed import printed

L = ("line1", "line2", "line3")

EXPECTED = {
    "1": {"integrand": {"A", "B"}, "tensor": {"printed"}},
    "4": {"residuals": {"printed"}},
    "6": {"R": {"printed"}},
    "8": {"Rz": {"printed"}},
    "9": {"Rx": {"printed"}},
    "10": {"R": {"printed"}},
    "12": {"Ry": {"printed"}},
    "13": {"Omega_phi": {"printed"}, "Omega_theta": {"printed"}, "Omega_psi": {"printed"}},
    "14": {"Omega": {"printed"}},
    "15": {p: {"A", "B"} for p in L},
    "16": {"beta": {"printed"}},
    "17": {"line1": {"A", "B"}, "line2": {"A", "B", "C"}, "line3": {"printed"}},
    "18": {"line4": {"printed"}, "line5": {"A", "B"}, "line6": {"A", "B"}},
    "19": {"residual": {"A", "B"}},
    "20": {"integral": {"printed"}},
    "23": {"tan_alpha": {"A", "B"}},
    "24": {"residual": {"printed"}},
    "25": {"xyz": {"A", "B"}},
    "27": {"R": {"printed"}},
    "28": {"dF": {"printed"}},
    "31": {"dF": {"A", "B"}},
    "34": {"cos_chi": {"printed"}},
    "35": {"dF": {"printed"}},
    "36": {"chi_deg": {"printed"}, "ratio": {"printed"}},
    "38": {"cos_chi": {"A", "B"}},
    "40": {"integrand": {"printed"}, "limits": {"printed"}},
    "41": {"integrand": {"printed"}},
    "42": {"r_cone": {"A", "B"}, "xyz": {"A", "B"}},
    "43": {"integrand": {"A", "B", "C"}},
    "44": {"B1": {"printed"}, "B2": {"printed"}},
    "45": {"Q": {"printed"}, "U": {"printed"}},
    "46": {"integrand": {"A", "B", "C"}},
    "47": {"K": {"printed"}},
    "48": {"V": {"printed"}},
    "49": {"K": {"printed"}},
    "50": {"W": {"printed"}},
    "51": {"line1": {"printed"}, "line2": {"printed"}, "line3": {"printed"},
           "line4": {"printed"}, "line5": {"A", "B"}, "line6": {"printed"}},
    "52": {"K1": {"printed"}, "K2": {"printed"}, "K3": {"printed"}},
    "53": {"g0": {"printed"}, "g1": {"printed"}, "g2": {"printed"}, "g3": {"printed"}},
    "54": {"G": {"printed"}, "G_C": {"A", "B"}, "G_T": {"printed"}},
    "55": {p: {"printed"} for p in L},
    "56": {"Omega_theta": {"printed"}},
    "57": {"Omega_phi": {"printed"}},
    "58": {"Omega_phi": {"A", "B"}},
    "59": {"Omega_phi": {"printed"}},
    "61": {"residual": {"printed"}},
}

SHAPES = {
    ("1", "integrand"): (3, 1), ("1", "tensor"): (3, 1), ("4", "residuals"): (3, 1),
    ("6", "R"): (3, 3), ("8", "Rz"): (3, 3), ("9", "Rx"): (3, 3), ("10", "R"): (3, 3),
    ("12", "Ry"): (3, 3), ("14", "Omega"): (3, 1), ("25", "xyz"): (3, 1), ("27", "R"): (3, 3),
    ("28", "dF"): (2, 1), ("31", "dF"): (3, 1), ("35", "dF"): (3, 1),
    ("40", "integrand"): (3, 1), ("40", "limits"): (2, 1), ("41", "integrand"): (3, 1),
    ("42", "r_cone"): (3, 1), ("42", "xyz"): (3, 1), ("43", "integrand"): (3, 1),
    ("46", "integrand"): (3, 1), ("47", "K"): (3, 1), ("49", "K"): (3, 1),
    ("51", "line1"): (2, 1), ("51", "line2"): (2, 1), ("51", "line3"): (2, 1),
}

ALLOWED = {v for v in vars(S).values() if isinstance(v, sp.Symbol)}
EXTRA_41 = {memo_printed.R_RHO, memo_printed.R_GAMMA, memo_printed.R_ALPHA}


def test_keys_parts_readings_present():
    out = printed()
    for eq, parts in EXPECTED.items():
        assert eq in out, eq
        for part, readings in parts.items():
            assert part in out[eq], (eq, part)
            assert readings <= set(out[eq][part]), (eq, part, set(out[eq][part]))


def test_values_are_sympy_and_use_only_shared_symbols():
    for eq, parts in printed().items():
        for part, readings in parts.items():
            for label, val in readings.items():
                assert isinstance(val, (sp.Expr, sp.MatrixBase)), (eq, part, label, type(val))
                allowed = ALLOWED | EXTRA_41 if eq == "41" else ALLOWED
                stray = val.free_symbols - allowed
                assert not stray, (eq, part, label, stray)
                if (eq, part) in SHAPES:
                    assert val.shape == SHAPES[(eq, part)], (eq, part, label, val.shape)


def test_cached():
    assert printed() is printed()
