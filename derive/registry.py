"""What the project emits and checks, in one list each.

GENERATED      generated/<name>.py  <-  "module:function" returning
               (doc, [symtop_gen.emitter.Function], [source files], optional constants)
CHECK_ROWS     "module:function" returning [derive.verify.Row]: symbolic checks beyond the memo,
               printed by `make check` in the table "Beyond the memo"
NUMERIC_CHECKS "module:function" returning [(name, value, limit, ok)]: numerical checks printed
               by `make check` (a failing one fails the check)

This file is not among any generated module's hashed sources, so adding an entry does not
touch the others.
"""
GENERATED = {
    "constants": "derive.codegen:module_constants",
    "shield_torque": "derive.codegen:module_shield_torque",
    "symtop_rhs": "derive.codegen:module_symtop_rhs",
    "invariants": "derive.codegen:module_invariants",
    "precession": "derive.codegen:module_precession",
    "instrument": "derive.emit_instrument:module_instrument",
    "partly_lit": "derive.emit_partly_lit:module_partly_lit",
    "scaled_state": "derive.emit_scaled_state:module_scaled_state",
    "sunline": "derive.emit_sunline:module_sunline",
    "general_body": "derive.emit_general_body:module_general_body",
    "quaternion": "derive.emit_quaternion:module_quaternion",
    "taylor_scaled": "derive.taylor:module_taylor_scaled",          # issue 3: Taylor recurrences
    "taylor_unrolled": "derive.taylor:module_taylor_unrolled",      # the same, fixed orders
    "linear_response": "derive.linear_response:module_linear_response",  # section 6: variational equations
}

CHECK_ROWS = [
    "derive.codegen:check_rows",
    "derive.general_body:check_rows",
    "derive.quaternion:check_rows",
    "derive.scaled_state:check_rows",
    "derive.taylor:check_rows",
    "derive.partly_lit:check_rows",
    "derive.instrument:check_rows",
    "derive.diffuse:check_rows",
    "derive.sunline_frame:check_rows",
    "derive.earth_orbit:check_rows",
    "derive.linear_response:check_rows",
]

NUMERIC_CHECKS = [
    "symtop_gen.verify.general_body:numeric_checks",
    "symtop_gen.analysis.fluctuations:numeric_checks",
    "symtop_gen.models.sunline:numeric_checks",
    "symtop_gen.verify.partly_lit:numeric_checks",
    "symtop_gen.analysis.linear_response:numeric_checks",
]


def resolve(ref):
    import importlib
    mod, fn = ref.split(":")
    return getattr(importlib.import_module(mod), fn)
