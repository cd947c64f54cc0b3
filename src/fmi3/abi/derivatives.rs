//! Variable dependencies (the ModelStructure at run time) and exact partial derivatives.

use super::*;

/// The number of inputs output `dependent` depends on directly (its `dependencies` in
/// the model description).
///
/// # Safety
/// `instance` must be NULL or a live instance; `n_dependencies` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    value_reference: fmi3ValueReference,
    n_dependencies: *mut usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(
            instance,
            Function::GetNumberOfVariableDependencies,
            |inst| {
                let n = inst.model.dependencies(value_reference)?.len();
                *out(n_dependencies, "nDependencies")? = n;
                Ok(OK)
            },
        )
    }
}

/// The inputs output `dependent` depends on directly, as the model description lists
/// them; every variable is a scalar (element index 0) and every kind is
/// `fmi3Dependent` (the model description gives no `dependenciesKind`).
///
/// # Safety
/// `instance` must be NULL or a live instance; the four arrays NULL or of length
/// `n_dependencies`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    element_indices_of_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_indices_of_independents: *mut usize,
    dependency_kinds: *mut fmi3DependencyKind,
    n_dependencies: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetVariableDependencies, |inst| {
            let deps = inst.model.dependencies(dependent)?;
            if n_dependencies != deps.len() {
                return Err(FmiError(format!(
                    "nDependencies = {n_dependencies} is not allowed: value reference \
                     {dependent} has {} (fmi3GetNumberOfVariableDependencies)",
                    deps.len()
                )));
            }
            let n = n_dependencies;
            let dependent_elements =
                slice_mut(element_indices_of_dependent, n, "elementIndicesOfDependent")?;
            let vrs = slice_mut(independents, n, "independents")?;
            let elements = slice_mut(
                element_indices_of_independents,
                n,
                "elementIndicesOfIndependents",
            )?;
            let kinds = slice_mut(dependency_kinds, n, "dependencyKinds")?;
            for k in 0..n {
                dependent_elements[k] = 0;
                vrs[k] = deps[k];
                elements[k] = 0;
                kinds[k] = DEPENDENT;
            }
            Ok(OK)
        })
    }
}

/// Exact partial derivatives of outputs (unknowns) with respect to inputs (knowns),
/// times the seed: J v.
///
/// # Safety
/// `instance` must be NULL or a live instance; the arrays NULL or of the given lengths.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetDirectionalDerivative, |inst| {
            lengths(n_seed, n_knowns, n_sensitivity, n_unknowns)?;
            let unknowns = slice(unknowns, n_unknowns, "unknowns")?;
            let knowns = slice(knowns, n_knowns, "knowns")?;
            let seed = slice(seed, n_seed, "seed")?;
            let result = slice_mut(sensitivity, n_sensitivity, "sensitivity")?;
            inst.model
                .directional_derivative(unknowns, knowns, seed, result)?;
            Ok(OK)
        })
    }
}

/// Exact partial derivatives of outputs (unknowns) with respect to inputs (knowns),
/// transposed, times the seed: v^T J.
///
/// # Safety
/// `instance` must be NULL or a live instance; the arrays NULL or of the given lengths.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetAdjointDerivative, |inst| {
            lengths(n_seed, n_unknowns, n_sensitivity, n_knowns)?;
            let unknowns = slice(unknowns, n_unknowns, "unknowns")?;
            let knowns = slice(knowns, n_knowns, "knowns")?;
            let seed = slice(seed, n_seed, "seed")?;
            let result = slice_mut(sensitivity, n_sensitivity, "sensitivity")?;
            inst.model
                .adjoint_derivative(unknowns, knowns, seed, result)?;
            Ok(OK)
        })
    }
}

/// The seed has one value per variable it seeds, the sensitivity one per variable it
/// gives (every railride variable is a scalar).
fn lengths(
    n_seed: usize,
    n_seeded: usize,
    n_sensitivity: usize,
    n_given: usize,
) -> Result<(), FmiError> {
    if n_seed != n_seeded || n_sensitivity != n_given {
        return Err(FmiError(format!(
            "nSeed = {n_seed} and nSensitivity = {n_sensitivity} are not allowed: they must \
             be {n_seeded} and {n_given} (one per scalar variable)"
        )));
    }
    Ok(())
}
