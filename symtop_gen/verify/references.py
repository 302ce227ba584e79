"""What each generated module is checked against: one place, printed by `make check`.

For every module of generated/ (derive/registry.py GENERATED): the independent references --
each built without the derive/ code that produced the module (a quadrature written from the
physics, another library, a closed form of the literature, a conservation law, a second
derivation route) -- and the test node that compares against it.  tests/test_references.py
holds the table to the registry (every module has an entry) and to the tests (every named test
exists).  The mutation run (`make mutate`, docs/reference/mutations.md) shows which of these
tests catch a wrong formula.
"""

#: {generated module: [(reference, test node id)]}
REFERENCES = {
    "constants": [
        ("SciPy's CODATA / IAU constants and the memo's numbers (f_Sun, wind N, V, V_orb)",
         "tests/test_references.py::test_constants_against_scipy_codata_and_the_memo"),
    ],
    "shield_torque": [
        ("surface-force quadrature written in the test (specular + Lambertian + absorbed, "
         "complex-step surface normals), every optics option on",
         "tests/test_references.py::test_k1_u_plus_k0_against_torque_and_quadrature"),
        ("the same quadrature: k0 as the diffuse-cone change of the torque",
         "tests/test_references.py::test_k0_is_the_diffuse_cone_term_of_the_quadrature"),
        ("the validity margins against cos(chi) over the quadrature's surface normals",
         "tests/test_references.py::test_validity_margins_against_the_surface_normals"),
        ("SciPy's Rotation ('ZXZ') for body_direction",
         "tests/test_references.py::test_euler_matrix_is_scipy_rotation"),
        ("the quadrature per surface for G_C, G_T (memo eq. 54) and eq. 61's residual, its "
         "alpha-derivative by central differences",
         "tests/test_references.py::test_G_parts_and_nulling_residual_against_the_quadrature"),
        ("make check's 2-D quadrature of r x dF (symtop_gen/verify/check.py)",
         "tests/test_torques.py::test_generated_torque_matches_quadrature"),
    ],
    "symtop_rhs": [
        ("Euler's equations I w' + w x I w = K with w from rotation matrices and K from the "
         "surface quadrature", "tests/test_references.py::"
         "test_accelerations_satisfy_eulers_equations_with_the_quadrature_torque"),
        ("SciPy's DOP853 on the same equations (the integrator, not the formulas)",
         "tests/test_dynamics.py::test_compiled_agrees_with_scipy"),
    ],
    "invariants": [
        ("T = w.I w/2, |I w|, R^T I w with w from rotation matrices", "tests/test_references.py::"
         "test_accelerations_satisfy_eulers_equations_with_the_quadrature_torque"),
        ("the same for invariants_general, invariants_quat, invariants_sunline (other modules)",
         "tests/test_references.py::test_invariants_of_the_other_formulations_against_rotation_matrices"),
    ],
    "precession": [
        ("the exact mean precession rate of the full equations (a second route to eq. 57: "
         "the solution, not the fast-top expansion)",
         "tests/test_exact.py::test_mean_rate_against_eq57"),
        ("the integrated equations of motion (30 days)",
         "tests/test_dynamics.py::test_mean_precession_matches_eq57"),
        ("eq. 61's residual from the quadrature's G, its derivative by central differences",
         "tests/test_references.py::test_G_parts_and_nulling_residual_against_the_quadrature"),
        ("the nulling angle stops the integrated precession",
         "tests/test_dynamics.py::test_nulling_angle_stops_precession"),
    ],
    "instrument": [
        ("a star placed on the scan circle at a known phase (geometry built in the test)",
         "tests/test_instrument.py::test_transit_of_star_on_scan_circle_at_known_phase"),
        ("the torque-free coning of the axis about L (rotation matrices, a torque-free run)",
         "tests/test_references.py::test_nutation_rate_is_the_coning_rate_of_the_axis_about_L"),
        ("round trip longitude/latitude -> unit vector -> longitude/latitude",
         "tests/test_instrument.py::test_ecliptic_round_trip"),
    ],
    "partly_lit": [
        ("Romberg quadrature of the lit part of the cone",
         "tests/test_partly_lit.py::test_vs_romberg_quadrature"),
        ("the partly lit potential of the energy: -dV/du is st.torque's k (central differences)",
         "tests/test_references.py::test_partly_lit_potential_is_minus_the_integral_of_the_torque"),
        ("continuity with the fully lit closed form (the fully lit side's own step)",
         "tests/test_properties.py::test_torque_continuous_across_the_lit_boundary"),
    ],
    "scaled_state": [
        ("the plain equations of motion in the scaled variables (chain rule, numerically)",
         "tests/test_scaled.py::test_generated_rhs_is_the_plain_rhs_in_scaled_variables"),
        ("st.simulate on the plain state", "tests/test_scaled.py::test_agrees_with_simulate"),
    ],
    "sunline": [
        ("Kepler's equation solved by SciPy (brentq): E, lambda', lambda'', (a/r)^2",
         "tests/test_sunline.py::test_orbit_state_against_kepler"),
        ("(1 AU/r)^2 = 1/(1 -+ e)^2 at perihelion / aphelion and st.torque at 1 AU",
         "tests/test_references.py::test_sunline_pressure_is_inverse_square_of_the_distance"),
        ("the circular-orbit motion on the clock int (a/r)^2 dt (Kepler's second law)",
         "tests/test_references.py::test_sunline_precession_modulation_follows_the_orbit"),
        ("invariants_sunline: the body rate of the rotation matrices plus R (0, lambda', 0)",
         "tests/test_references.py::test_invariants_of_the_other_formulations_against_rotation_matrices"),
        ("inertial L conserved without torque (rotated by lambda about Y)",
         "tests/test_sunline.py::test_torque_free_momentum_fixed_inertially"),
    ],
    "general_body": [
        ("Euler's equations with unequal moments and the quadrature torque",
         "tests/test_references.py::"
         "test_accelerations_satisfy_eulers_equations_with_the_quadrature_torque"),
        ("invariants_general against w from rotation matrices",
         "tests/test_references.py::test_invariants_of_the_other_formulations_against_rotation_matrices"),
        ("E = T + V and L.p conserved for any rigid body under the shield torque",
         "tests/test_general_body.py::test_asymmetric_body_with_torque_keeps_its_integrals"),
    ],
    "quaternion": [
        ("SciPy's Rotation.from_quat, complex-step R', Euler's equations with the quadrature "
         "torque", "tests/test_references.py::"
         "test_quaternion_module_against_scipy_rotation_and_eulers_equations"),
        ("the Euler-angle formulation (a second derivation route)",
         "tests/test_quaternion.py::test_quaternion_agrees_with_euler_fame"),
    ],
    "sunline_bodies": [
        ("a second derivation route: the symmetric top's own Sun-line frame terms "
         "(derive/sunline_frame.py), which rhs_general_sunline must give at I_x = I_y",
         "tests/test_system_description.py::"
         "test_general_body_in_the_sunline_frame_reduces_to_the_symmetric_top"),
        ("the Euler-angle derivation of the same motion: the quaternion state relative to the "
         "turning frame must follow the Euler-angle run (Sun line, Kepler orbit)",
         "tests/test_system_description.py::"
         "test_sunline_quaternion_formulations_follow_the_euler_run"),
        ("the same for any body (I_x != I_y): Euler angles vs quaternions",
         "tests/test_system_description.py::"
         "test_general_body_in_the_sunline_frame_euler_and_quaternion_agree"),
    ],
    "band_torque": [
        ("a triangle-mesh reference written in the tests (flat facets, each lit or not by a ray "
         "test against the mesh): converges as 1/N^2 to the derived k(u)",
         "tests/test_shapes.py::test_mesh_converges_as_h_squared_to_fame_partly_lit"),
        ("the same mesh for a closed can", "tests/test_shapes.py::"
         "test_mesh_converges_as_h_squared_to_a_closed_can"),
        ("the memo's cone and flat top (generated shield_torque, partly_lit): FAME built from "
         "bands", "tests/test_shapes.py::test_fame_from_bands_equals_st_fame"),
        ("the fused shield run of st.FAME (accel_symtop_scalar_k against rhs_symtop's "
         "closed forms)", "tests/test_shape_simulate.py::"
         "test_fame_from_bands_follows_fame_under_a_fixed_sun"),
    ],
    "taylor_scaled": [
        ("the compiled DOP853 on the scaled state (another method)",
         "tests/test_taylor.py::test_agrees_with_simulate_scaled"),
        ("SymPy's series of the solution (differentiation, not recurrences)",
         "tests/test_taylor.py::test_kernel_reproduces_the_sympy_series"),
    ],
    "taylor_unrolled": [
        ("the looped recurrences (an independently emitted form)",
         "tests/test_taylor.py::test_unrolled_kernels_are_the_looped_ones"),
        ("the compiled DOP853 on the scaled state",
         "tests/test_taylor.py::test_agrees_with_simulate_scaled"),
    ],
    "taylor_sunline": [
        ("the compiled DOP853 on generated rhs_symtop_sunline (plain state, the orbit by Newton "
         "on Kepler's equation at every call), circular and Kepler orbits",
         "tests/test_taylor_sunline.py::test_agrees_with_dop853_on_the_plain_equations"),
        ("Kepler's equation solved by SciPy and the true anomaly's half-angle formula: the "
         "start anomaly, lambda', lambda'', (1 AU/r)^2 at nu, and nu carried by the kernel",
         "tests/test_taylor_sunline.py::test_true_anomaly_against_keplers_equation"),
        ("generated rhs_symtop_sunline and its central differences along the flow (the first "
         "two Taylor coefficients)",
         "tests/test_taylor_sunline.py::test_first_coefficients_are_the_sunline_rhs"),
    ],
    "taylor_partly_lit": [
        ("mpmath's Taylor series of sqrt, asin, acos, atan and half-integer powers (the new "
         "recurrences), to order 20",
         "tests/test_taylor_partly_lit.py::test_new_recurrences_match_mpmath"),
        ("generated rhs_symtop_any (the partly lit torque's right-hand side): the kernel's first "
         "coefficients", "tests/test_taylor_partly_lit.py::test_partly_lit_kernel_first_order_is_rhs_symtop_any"),
        ("the exact solution (st.exact_motion, regime crossing) through three boundary crossings",
         "tests/test_taylor_partly_lit.py::test_agrees_with_exact_solution"),
    ],
    "taylor_table": [
        ("the exact solution of the shadowed top (st.exact_motion of the shape: V(u) from the "
         "table by quadrature), fixed Sun, within one cell and across cell edges",
         "tests/test_shape_table_taylor.py::test_a_shadowed_shape_in_taylor_against_its_exact_motion"),
        ("the exact solution across cell edges (a nutation through several cells)",
         "tests/test_shape_table_taylor.py::test_a_nutation_across_cell_edges_in_taylor_against_its_exact_motion"),
        ("the compiled DOP853 on the shape's Sun-line right-hand side (k from the table by its "
         "runtime form), circular and Kepler orbits",
         "tests/test_shape_table_taylor.py::test_a_shadowed_shape_in_taylor_in_the_sun_line_frame_against_dop853"),
        ("st.FAME's exact partly lit motion (the memo's shield in closed form), for FAME "
         "built from bands with its partly lit piece fitted as a table",
         "tests/test_shape_table_taylor.py::test_a_closed_form_piece_fitted_as_a_table_meets_its_closed_form"),
    ],
    "taylor_fields": [
        ("mpmath's Picard iteration on the derivation's SymPy expressions, the fields' pressure "
         "and normalized direction expanded in the test from the grid values",
         "tests/test_fields_taylor.py::test_kernel_reproduces_the_sympy_series"),
        ("models.fields' right-hand side (rhs_fields: the generated shield torque of each field "
         "at its interpolated pressure and direction): the first coefficients",
         "tests/test_fields_taylor.py::test_first_coefficients_are_the_fields_rhs"),
        ("the compiled DOP853 on rhs_fields (another method, stepping over the grid nodes), "
         "Catmull-Rom and linear interpolation",
         "tests/test_fields_taylor.py::test_runs_agree_with_dop853"),
        ("the looped recurrences (the unrolled kernels)",
         "tests/test_fields_taylor.py::test_unrolled_kernels_are_the_looped_ones"),
    ],
    "exact": [
        ("the compiled DOP853 on the equations of motion, theta' where it is large",
         "tests/test_exact.py::test_state_and_rates_between_turning_points"),
        ("mpmath's and SciPy's Jacobi functions and Carlson integrals (the runtime's)",
         "tests/test_exact.py::test_jacobi_against_mpmath"),
        ("finite differences of the exact period (design sensitivities)",
         "tests/test_exact.py::test_period_sensitivities_against_finite_differences"),
    ],
    "dop853_kernels": [
        ("SciPy's DOP853 tableau and steps", "tests/test_integrator.py::test_coefficients_identical_to_scipy"),
        ("closed-form solutions (harmonic oscillator, Kepler e = 0.5)",
         "tests/test_integrator.py::test_harmonic_oscillator_matches_scipy_and_exact"),
    ],
    "linear_response": [
        ("finite differences of the right-hand side",
         "tests/test_linear_response.py::test_emitted_jacobian_against_finite_differences"),
        ("central differences of rhs_symtop for every entry of both Jacobians",
         "tests/test_references.py::test_whole_jacobians_against_central_differences"),
        ("rotation matrices (the node frame's skew part) and central differences",
         "tests/test_references.py::test_attitude_error_against_rotation_matrices_and_differences"),
        ("a Monte Carlo of the nonlinear equations",
         "tests/test_linear_response.py::test_predicted_psd_against_a_small_monte_carlo"),
        ("the instrument's transit times (attitude error along scan)",
         "tests/test_linear_response.py::test_along_scan_error_is_the_timing_error_times_the_scan_rate"),
    ],
}


def table_markdown():
    """The mapping as a markdown table: module | reference | test."""
    lines = ["| generated module | independent reference | test |", "|---|---|---|"]
    for module, refs in REFERENCES.items():
        for i, (ref, node) in enumerate(refs):
            lines.append("| %s | %s | `%s` |" % (module if i == 0 else "", ref, node))
    return "\n".join(lines)
