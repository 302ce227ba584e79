"""The TOML form of an axisymmetric spacecraft: a ``[shape]`` table with ``[[shape.band]]``
tables, for the command line and for scripts.

    [shape]
    I_xy = 109.1            # kg m^2
    I_z = 145.5             # kg m^2

    [[shape.band]]          # the flat top
    p0 = [0.0, 0.5]         # (r, z), m
    p1 = [0.8, 0.5]
    specular = 0.1          # front face; the back face is the same unless [shape.band.back]

    [[shape.band]]          # the shield
    p0 = [0.8, 0.5]
    p1 = [1.6, 0.358943]
    specular = 0.3
    emissivity = 0.8        # optional: thermal re-emission (both faces need one)
    back = { specular = 0.0, diffuse = 0.2, emissivity = 0.6 }

or ``preset = "gaia_like_sunshield"`` (symtop_gen.models.shape_presets.PRESETS) instead of the
bands, with optional I_xy, I_z overriding the preset's.  Every key is checked: an unknown key,
a missing one or a bad value is a ValueError naming it (``shape.band[1].p0``).
"""
from pathlib import Path

from symtop_gen.models.shape import AxisymmetricSpacecraft, Band, Optics, Shape

SHAPE_KEYS = ("I_xy", "I_z", "band", "preset", "shadows")
BAND_KEYS = ("p0", "p1", "specular", "diffuse", "emissivity", "back")
OPTICS_KEYS = ("specular", "diffuse", "emissivity")


def _unknown(where, table, keys):
    if not isinstance(table, dict):
        raise ValueError(f"{where} must be a table, got {table!r}")
    bad = sorted(set(table) - set(keys))
    if bad:
        raise ValueError(f"{where}: unknown key(s) {bad}; valid keys: {list(keys)}")


def _number(where, v):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ValueError(f"{where} must be a number, got {v!r}")
    return float(v)


def _renamed(where, e):
    """A ValueError from Band/Optics, its message prefixed with where it came from."""
    return ValueError(f"{where}: {e}")


def band_from_table(t, where="shape.band[0]"):
    _unknown(where, t, BAND_KEYS)
    for k in ("p0", "p1"):
        if k not in t:
            raise ValueError(f"{where}.{k} is missing: a band needs p0 = [r, z] and p1 = [r, z] (m)")
        if not isinstance(t[k], list) or len(t[k]) != 2:
            raise ValueError(f"{where}.{k} must be [r, z] in m, got {t[k]!r}")
    p0 = [_number(f"{where}.p0[{i}]", v) for i, v in enumerate(t["p0"])]
    p1 = [_number(f"{where}.p1[{i}]", v) for i, v in enumerate(t["p1"])]
    kw = {k: _number(f"{where}.{k}", t[k]) for k in OPTICS_KEYS if k in t}
    back = None
    if "back" in t:
        _unknown(f"{where}.back", t["back"], OPTICS_KEYS)
        try:
            back = Optics(**{k: _number(f"{where}.back.{k}", v) for k, v in t["back"].items()})
        except ValueError as e:
            raise _renamed(f"{where}.back", e) from None
    try:
        return Band(p0, p1, back=back, **kw)
    except ValueError as e:
        raise _renamed(where, e) from None


def spacecraft_from_table(t, where="shape"):
    """An AxisymmetricSpacecraft from the ``[shape]`` table (a dict, as tomllib reads it)."""
    _unknown(where, t, SHAPE_KEYS)
    if "preset" in t:
        from symtop_gen.models.shape_presets import PRESETS
        if "band" in t:
            raise ValueError(f"{where}: give either preset or [[{where}.band]] tables, not both")
        name = t["preset"]
        if name not in PRESETS:
            raise ValueError(f"{where}.preset must be one of {sorted(PRESETS)}, got {name!r}")
        sc = PRESETS[name]()
        if "I_xy" in t or "I_z" in t or "shadows" in t:
            sc = AxisymmetricSpacecraft(sc.shape, I_xy=_number(f"{where}.I_xy", t.get("I_xy", sc.I_xy)),
                                        I_z=_number(f"{where}.I_z", t.get("I_z", sc.I_z)),
                                        shadows=_shadows(t, where, sc.shadows))
        return sc
    for k in ("I_xy", "I_z"):
        if k not in t:
            raise ValueError(f"{where}.{k} is missing (kg m^2)")
    bands = t.get("band")
    if not isinstance(bands, list) or not bands:
        raise ValueError(f"{where}: give at least one [[{where}.band]] table (or a preset)")
    shape = Shape([band_from_table(b, f"{where}.band[{i}]") for i, b in enumerate(bands)])
    return AxisymmetricSpacecraft(shape, I_xy=_number(f"{where}.I_xy", t["I_xy"]),
                                  I_z=_number(f"{where}.I_z", t["I_z"]),
                                  shadows=_shadows(t, where, True))


def _shadows(t, where, default):
    """The ``shadows`` key: true (the shadow table outside the closed-form range) or false."""
    v = t.get("shadows", default)
    if not isinstance(v, bool):
        raise ValueError(f"{where}.shadows must be true or false, got {v!r}")
    return v


def load_spacecraft(path):
    """The AxisymmetricSpacecraft of a TOML file's ``[shape]`` table.  Raises ValueError for a
    file that is not TOML, has no [shape] table, or a bad key (named)."""
    try:
        import tomllib
    except ModuleNotFoundError:                  # Python < 3.11
        import tomli as tomllib
    try:
        cfg = tomllib.loads(Path(path).read_text())
    except OSError as e:
        raise ValueError(f"cannot read {path}: {e}") from None
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{path} is not valid TOML: {e}") from None
    if "shape" not in cfg:
        raise ValueError(f"{path} has no [shape] table")
    return spacecraft_from_table(cfg["shape"])
