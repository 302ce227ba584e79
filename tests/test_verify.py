"""The verdict table: every numbered equation has a row; the errata found are the expected ones."""
import re

EXPECTED_ERRATA = {
    ("28", "component 2"),             # dF_parallel: printed with cos(gamma_N) < 0, wrong sign
    ("31", "reading B: printed = derived x (-1) (every component)"),
    ("41", "x (1/P)"),                 # the P factor is missing
    ("48", "sign of the term -B_2*(2*sin(alpha)**2 - cos(alpha)**2)"),
    ("49-50", "x (-1)"),               # so the memo's own limit of eq 48 is -W
    ("51", "Omega_phi should be Omega_psi"),
}


def test_every_equation_has_a_row(verdict_rows):
    eqs = {r.eq for r in verdict_rows}
    for n in range(1, 62):
        assert str(n) in eqs, n


def test_errata_are_the_known_ones(verdict_rows):
    errata = [r for r in verdict_rows if r.verdict == "erratum"]
    for eq, text in EXPECTED_ERRATA:
        assert any(r.eq == eq and text in r.detail for r in errata), (eq, text)
    assert len(errata) == len(EXPECTED_ERRATA), [(r.eq, r.detail) for r in errata]


def test_ambiguous_readings_resolved(verdict_rows):
    want = {"15": "reading B", "17": "reading B", "19": "reading B", "25": "reading A",
            "38": "reading B", "43": "reading C", "46": "reading C", "54": "reading B",
            "58": "reading B"}
    for eq, reading in want.items():
        rs = [r for r in verdict_rows if r.eq == eq and r.verdict == "agrees"]
        assert rs and all(reading in r.detail for r in rs if "reading" in r.detail), eq


def test_verdicts_are_from_the_allowed_set(verdict_rows):
    for r in verdict_rows:
        assert r.verdict in ("agrees", "erratum", "not comparable"), r


def test_edit_search_finds_a_planted_sign_error():
    import sympy as sp
    from symtop_gen.derive import symbols as S
    from symtop_gen.derive.verify import compare
    derived = S.a * sp.cos(S.alpha) + S.b * sp.sin(S.alpha) ** 2
    row = compare("x", "planted", derived, {"printed": S.a * sp.cos(S.alpha) - S.b * sp.sin(S.alpha) ** 2})
    assert row.verdict == "erratum" and re.search(r"sign of the term -b\*sin\(alpha\)\*\*2", row.detail)
    row = compare("x", "planted", derived, {"printed": 2 * derived})
    assert "x (2)" in row.detail
