"""What the project emits and checks, in one list each.

GENERATED      generated/<name>.py  <-  "module:function" returning
               (doc, [symtop_gen.codegen.emitter.Function], [source files], optional constants)
CHECK_ROWS     "module:function" returning [derive.verify.Row]: symbolic checks beyond the memo,
               printed by `make check` in the table "Beyond the memo"
NUMERIC_CHECKS "module:function" returning [(name, value, limit, ok)]: numerical checks printed
               by `make check` (a failing one fails the check)

This file is not among any generated module's hashed sources, so adding an entry does not
touch the others.
"""
GENERATED = {
    "constants": "symtop_gen.derive.codegen:module_constants",
    "shield_torque": "symtop_gen.derive.codegen:module_shield_torque",
    "symtop_rhs": "symtop_gen.derive.codegen:module_symtop_rhs",
    "invariants": "symtop_gen.derive.codegen:module_invariants",
    "precession": "symtop_gen.derive.codegen:module_precession",
    "instrument": "symtop_gen.derive.emit_instrument:module_instrument",
    "partly_lit": "symtop_gen.derive.emit_partly_lit:module_partly_lit",
    "scaled_state": "symtop_gen.derive.emit_scaled_state:module_scaled_state",
    "sunline": "symtop_gen.derive.emit_sunline:module_sunline",
    "general_body": "symtop_gen.derive.emit_general_body:module_general_body",
    "quaternion": "symtop_gen.derive.emit_quaternion:module_quaternion",
    "sunline_bodies": "symtop_gen.derive.emit_sunline_bodies:module_sunline_bodies",
    "taylor_scaled": "symtop_gen.derive.taylor:module_taylor_scaled",          # Taylor recurrences
    "taylor_unrolled": "symtop_gen.derive.taylor:module_taylor_unrolled",      # the same, fixed orders
    "taylor_sunline": "symtop_gen.derive.taylor_sunline:module_taylor_sunline",  # Sun-line Taylor
    "taylor_partly_lit": "symtop_gen.derive.taylor_partly_lit:module_taylor_partly_lit",  # partly lit Taylor
    "taylor_fields": "symtop_gen.derive.taylor_fields:module_taylor_fields",  # fields' Taylor
    "taylor_table": "symtop_gen.derive.taylor_table:module_taylor_table",  # a shape's table cells
    "exact": "symtop_gen.derive.exact:module_exact",                # exact solution: f(c), E, L.p
    "dop853_kernels": "symtop_gen.derive.dop853_kernels:module_dop853_kernels",  # DOP853 step kernels
    "linear_response": "symtop_gen.derive.linear_response:module_linear_response",  # variational equations
    "band_torque": "symtop_gen.derive.emit_band_torque:module_band_torque",  # axisymmetric shapes
}

CHECK_ROWS = [
    "symtop_gen.derive.codegen:check_rows",
    "symtop_gen.derive.general_body:check_rows",
    "symtop_gen.derive.quaternion:check_rows",
    "symtop_gen.derive.scaled_state:check_rows",
    "symtop_gen.derive.taylor:check_rows",
    "symtop_gen.derive.taylor_sunline:check_rows",
    "symtop_gen.derive.taylor_partly_lit:check_rows",
    "symtop_gen.derive.taylor_fields:check_rows",
    "symtop_gen.derive.taylor_table:check_rows",
    "symtop_gen.derive.partly_lit:check_rows",
    "symtop_gen.derive.instrument:check_rows",
    "symtop_gen.derive.diffuse:check_rows",
    "symtop_gen.derive.sunline_frame:check_rows",
    "symtop_gen.derive.sunline_bodies:check_rows",
    "symtop_gen.derive.earth_orbit:check_rows",
    "symtop_gen.derive.exact:check_rows",
    "symtop_gen.derive.linear_response:check_rows",
    "symtop_gen.derive.band_torque:check_rows",
]

NUMERIC_CHECKS = [
    "symtop_gen.verify.general_body:numeric_checks",
    "symtop_gen.analysis.fluctuations:numeric_checks",
    "symtop_gen.verify.sunline:numeric_checks",
    "symtop_gen.verify.partly_lit:numeric_checks",
    "symtop_gen.verify.exact:numeric_checks",
    "symtop_gen.analysis.linear_response:numeric_checks",
    "symtop_gen.verify.shapes:numeric_checks",
]


def resolve(ref):
    import importlib
    mod, fn = ref.split(":")
    return getattr(importlib.import_module(mod), fn)
