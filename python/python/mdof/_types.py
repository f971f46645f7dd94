"""The typed classes of mdof's JSON documents (``mdof.solution/2`` and ``mdof.check/1``).

Written by ``python/tools/generate_types.py`` from ``schema/*.schema.json``: do not edit.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar, Dict, List, Optional, Tuple, Union

from ._record import Document, Record, _optional


@dataclass(frozen=True)
class Coefficient(Record):
    """An item of `beam.coefficients[]` in the JSON.

    Attributes:
        col (int)
        definitions (List[str]): Definitions the formula uses (`"b = L - a"`).
        formula (str): The deflection at x under a unit load at a, in the problem-file
            syntax.
        row (int)
        value (str)
    """

    col: int
    definitions: List[str]
    formula: str
    row: int
    value: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('col', 'col'), ('definitions', 'definitions'), ('formula', 'formula'), ('row', 'row'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Coefficient:
        return cls(
            col=d['col'],
            definitions=d['definitions'],
            formula=d['formula'],
            row=d['row'],
            value=d['value'],
        )


@dataclass(frozen=True)
class Station(Record):
    """An item of `beam.stations[]` in the JSON.

    Attributes:
        at (str): Distance from x = 0 (the clamp of a cantilever, the left support
            otherwise).
        beam_share (str)
        mass (str): The lumped mass: the point mass plus the beam's share.
        point_mass (str)
    """

    at: str
    beam_share: str
    mass: str
    point_mass: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('at', 'at'), ('beam_share', 'beam_share'), ('mass', 'mass'), ('point_mass', 'point_mass'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Station:
        return cls(
            at=d['at'],
            beam_share=d['beam_share'],
            mass=d['mass'],
            point_mass=d['point_mass'],
        )


@dataclass(frozen=True)
class Beam(Record):
    """The value of `beam` in the JSON.

    Attributes:
        coefficients (List[Coefficient])
        dropped_at_supports (List[List[str]]): Mass shares dropped at the supports:
            `[position, mass]`.
        ei (str)
        length (str)
        segments (Optional[int]): The number of load-sharing segments; null without a
            distributed mass.
        stations (List[Station])
        support (str): As in the problem file: `cantilever`, `simply-supported`, `clamped-
            clamped`.
    """

    coefficients: List[Coefficient]
    dropped_at_supports: List[List[str]]
    ei: str
    length: str
    segments: Optional[int]
    stations: List[Station]
    support: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('coefficients', 'coefficients'), ('dropped_at_supports', 'dropped_at_supports'), ('ei', 'ei'), ('length', 'length'), ('segments', 'segments'), ('stations', 'stations'), ('support', 'support'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Beam:
        return cls(
            coefficients=[Coefficient._from_json(x) for x in d['coefficients']],
            dropped_at_supports=d['dropped_at_supports'],
            ei=d['ei'],
            length=d['length'],
            segments=d['segments'],
            stations=[Station._from_json(x) for x in d['stations']],
            support=d['support'],
        )


@dataclass(frozen=True)
class Factor(Record):
    """An item of `characteristic_polynomial.at_values.factors[]` in the JSON.

    Attributes:
        factor (str)
        irreducible (str): `proven`: no further factor over the rationals exists;
            `not_proven`: none was found.
        multiplicity (int)
    """

    factor: str
    irreducible: str
    multiplicity: int
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('factor', 'factor'), ('irreducible', 'irreducible'), ('multiplicity', 'multiplicity'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Factor:
        return cls(
            factor=d['factor'],
            irreducible=d['irreducible'],
            multiplicity=d['multiplicity'],
        )


@dataclass(frozen=True)
class Polynomial(Record):
    """The value of `characteristic_polynomial.at_values` in the JSON.

    Attributes:
        content (Optional[str]): The factor free of lambda (sign, number and parameters).
        expanded (str): det(K - lambda M) expanded, in `lambda`.
        factored (Optional[str]): Null when the polynomial is too large to factor (more than
            12 coordinates).
        factors (Optional[List[Factor]])
    """

    content: Optional[str]
    expanded: str
    factored: Optional[str]
    factors: Optional[List[Factor]]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('content', 'content'), ('expanded', 'expanded'), ('factored', 'factored'), ('factors', 'factors'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Polynomial:
        return cls(
            content=d['content'],
            expanded=d['expanded'],
            factored=d['factored'],
            factors=_optional(d['factors'], lambda v: [Factor._from_json(x) for x in v]),
        )


@dataclass(frozen=True)
class Characteristic(Record):
    """The value of `characteristic_polynomial` in the JSON.

    Attributes:
        at_values (Optional[Polynomial]): The same with every parameter value substituted
            exactly; null when a parameter has no value or the polynomial has no parameters.
        content (Optional[str])
        expanded (str)
        factored (Optional[str]): Null when the polynomial is too large to factor (more than
            12 coordinates).
        factors (Optional[List[Factor]])
        variable (str): Always `lambda` (= omega^2).
    """

    at_values: Optional[Polynomial]
    content: Optional[str]
    expanded: str
    factored: Optional[str]
    factors: Optional[List[Factor]]
    variable: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('at_values', 'at_values'), ('content', 'content'), ('expanded', 'expanded'), ('factored', 'factored'), ('factors', 'factors'), ('variable', 'variable'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Characteristic:
        return cls(
            at_values=_optional(d['at_values'], lambda v: Polynomial._from_json(v)),
            content=d['content'],
            expanded=d['expanded'],
            factored=d['factored'],
            factors=_optional(d['factors'], lambda v: [Factor._from_json(x) for x in v]),
            variable=d['variable'],
        )


@dataclass(frozen=True)
class Complex(Record):
    """The value of `damping.modes[].eigenvalue` in the JSON.

    Attributes:
        im (float)
        re (float)
    """

    im: float
    re: float
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('im', 'im'), ('re', 're'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Complex:
        return cls(
            im=d['im'],
            re=d['re'],
        )


@dataclass(frozen=True)
class DampedMode(Record):
    """An item of `damping.modes[]` in the JSON.

    Attributes:
        damped_rad_per_s (Optional[float]): omega_d = Im(s); null for an over-damped root.
        damping_ratio (Optional[float]): zeta = -Re(s)/|s|; null for an over-damped (real)
            root.
        eigenvalue (Complex): s with Im(s) >= 0 (its conjugate is the other root of the
            pair).
        overdamped (bool): A real root: the motion does not oscillate.
        shape (List[Complex]): The displacement part of the complex mode, largest component
            1.
        undamped_rad_per_s (Optional[float]): |s|; null for an over-damped root.
    """

    damped_rad_per_s: Optional[float]
    damping_ratio: Optional[float]
    eigenvalue: Complex
    overdamped: bool
    shape: List[Complex]
    undamped_rad_per_s: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('damped_rad_per_s', 'damped_rad_per_s'), ('damping_ratio', 'damping_ratio'), ('eigenvalue', 'eigenvalue'), ('overdamped', 'overdamped'), ('shape', 'shape'), ('undamped_rad_per_s', 'undamped_rad_per_s'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> DampedMode:
        return cls(
            damped_rad_per_s=d['damped_rad_per_s'],
            damping_ratio=d['damping_ratio'],
            eigenvalue=Complex._from_json(d['eigenvalue']),
            overdamped=d['overdamped'],
            shape=[Complex._from_json(x) for x in d['shape']],
            undamped_rad_per_s=d['undamped_rad_per_s'],
        )


@dataclass(frozen=True)
class Damping(Record):
    """The value of `damping` in the JSON.

    Attributes:
        coupling (Optional[float]): The largest |(Phi^T C Phi)_ij| / sqrt(c_ii c_jj) off the
            diagonal.
        modal_damping_matrix (Optional[List[List[float]]]): Phi^T C Phi with the numeric
            modes (`mode_shapes.modes`); null without values.
        modal_damping_matrix_exact (Optional[List[List[str]]]): Phi^T C Phi with the exact
            modes; null unless every mode is exact.
        modal_damping_ratios (List[Optional[float]]): c_r / (2 m_r omega_r) for each
            undamped mode (null for rigid-body modes).
        modes (List[DampedMode]): The damped modes of the state-space form, ascending in
            |s|, one per conjugate pair.
        proportional (Optional[bool]): C M^-1 K = K M^-1 C; null when it cannot be decided
            without values.
        proportional_exact (bool): The test was exact (in the parameters, or with the values
            substituted exactly).
        residual (Optional[float]): max |(K + s C + s^2 M) x| relative, over the damped
            modes.
    """

    coupling: Optional[float]
    modal_damping_matrix: Optional[List[List[float]]]
    modal_damping_matrix_exact: Optional[List[List[str]]]
    modal_damping_ratios: List[Optional[float]]
    modes: List[DampedMode]
    proportional: Optional[bool]
    proportional_exact: bool
    residual: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('coupling', 'coupling'), ('modal_damping_matrix', 'modal_damping_matrix'), ('modal_damping_matrix_exact', 'modal_damping_matrix_exact'), ('modal_damping_ratios', 'modal_damping_ratios'), ('modes', 'modes'), ('proportional', 'proportional'), ('proportional_exact', 'proportional_exact'), ('residual', 'residual'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Damping:
        return cls(
            coupling=d['coupling'],
            modal_damping_matrix=d['modal_damping_matrix'],
            modal_damping_matrix_exact=d['modal_damping_matrix_exact'],
            modal_damping_ratios=d['modal_damping_ratios'],
            modes=[DampedMode._from_json(x) for x in d['modes']],
            proportional=d['proportional'],
            proportional_exact=d['proportional_exact'],
            residual=d['residual'],
        )


@dataclass(frozen=True)
class Influence(Record):
    """An item of `damping_influence[]` in the JSON.

    Attributes:
        coordinate (str): The coordinate given the unit displacement (velocity): column j.
        forces (List[str]): The forces needed at each coordinate, in order: k_1j ... k_nj.
    """

    coordinate: str
    forces: List[str]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('coordinate', 'coordinate'), ('forces', 'forces'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Influence:
        return cls(
            coordinate=d['coordinate'],
            forces=d['forces'],
        )


@dataclass(frozen=True)
class Dunkerley(Record):
    """The value of `dunkerley` in the JSON.

    Attributes:
        bound (str): Always `lower`.
        bound_holds (Optional[bool])
        determinant_method (Optional[float]): omega_1^2 by the determinant method.
        omega_squared (str): The estimate of omega_1^2, exactly (a lower bound).
        relative_error (Optional[float]): (omega_estimate - omega_1) / omega_1, signed.
        terms (List[str]): D_ii = a_ii m_ii: the inverse squared frequency of each mass
            alone.
        trace (str): trace(D) = sum of the terms, the estimate of 1/omega_1^2.
        value (Optional[float])
    """

    bound: str
    bound_holds: Optional[bool]
    determinant_method: Optional[float]
    omega_squared: str
    relative_error: Optional[float]
    terms: List[str]
    trace: str
    value: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('bound', 'bound'), ('bound_holds', 'bound_holds'), ('determinant_method', 'determinant_method'), ('omega_squared', 'omega_squared'), ('relative_error', 'relative_error'), ('terms', 'terms'), ('trace', 'trace'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Dunkerley:
        return cls(
            bound=d['bound'],
            bound_holds=d['bound_holds'],
            determinant_method=d['determinant_method'],
            omega_squared=d['omega_squared'],
            relative_error=d['relative_error'],
            terms=d['terms'],
            trace=d['trace'],
            value=d['value'],
        )


@dataclass(frozen=True)
class Eigenvalue(Record):
    """An item of `eigenvalues[]` in the JSON.

    Attributes:
        exact (Optional[str]): omega^2 in the parameters; null when the root has no closed
            form.
        exact_value (Optional[str]): omega^2 with the parameter values substituted exactly;
            null without values or closed form.
        multiplicity (int): How many times the eigenvalue is a root (1 for a simple root; a
            double root appears twice in the list, each with multiplicity 2).
        rigid_body (bool)
        value (Optional[float]): omega^2 in 1/s^2; null when a parameter has no value.
    """

    exact: Optional[str]
    exact_value: Optional[str]
    multiplicity: int
    rigid_body: bool
    value: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('exact', 'exact'), ('exact_value', 'exact_value'), ('multiplicity', 'multiplicity'), ('rigid_body', 'rigid_body'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Eigenvalue:
        return cls(
            exact=d['exact'],
            exact_value=d['exact_value'],
            multiplicity=d['multiplicity'],
            rigid_body=d['rigid_body'],
            value=d['value'],
        )


@dataclass(frozen=True)
class FormulaInput(Record):
    """An item of `elements.dampers[].formula.inputs[]` in the JSON.

    Attributes:
        name (str)
        value (str)
    """

    name: str
    value: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('name', 'name'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> FormulaInput:
        return cls(
            name=d['name'],
            value=d['value'],
        )


@dataclass(frozen=True)
class Formula(Record):
    """The value of `elements.dampers[].formula` in the JSON.

    Attributes:
        formula (str): `E*A/L`, `G*J/L`, `3*EI/L^3`.
        inputs (List[FormulaInput]): The inputs as typed, by name.
        kind (str): `axial`, `torsion` or `bending`.
        support (Optional[str]): For bending: `cantilever`, `fixed-guided`, `simply-
            supported`, `clamped-clamped`.
    """

    formula: str
    inputs: List[FormulaInput]
    kind: str
    support: Optional[str]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('formula', 'formula'), ('inputs', 'inputs'), ('kind', 'kind'), ('support', 'support'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Formula:
        return cls(
            formula=d['formula'],
            inputs=[FormulaInput._from_json(x) for x in d['inputs']],
            kind=d['kind'],
            support=d['support'],
        )


@dataclass(frozen=True)
class Connector(Record):
    """An item of `elements.dampers[]` in the JSON.

    Attributes:
        element (str): The element's label, as in `newton[].forces[].element`.
        formula (Optional[Formula]): The stiffness formula, for a spring given by one; null
            otherwise.
        from_ (str): `ground`, a coordinate, a point (`y - l1*theta`) or a moving ground
            (`h`), as typed.
        name (Optional[str])
        to (str)
        value (str): The stiffness or damping coefficient, exactly (a formula's result).
    """

    element: str
    formula: Optional[Formula]
    from_: str
    name: Optional[str]
    to: str
    value: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('element', 'element'), ('formula', 'formula'), ('from_', 'from'), ('name', 'name'), ('to', 'to'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Connector:
        return cls(
            element=d['element'],
            formula=_optional(d['formula'], lambda v: Formula._from_json(v)),
            from_=d['from'],
            name=d['name'],
            to=d['to'],
            value=d['value'],
        )


@dataclass(frozen=True)
class Force(Record):
    """An item of `elements.forces[]` in the JSON.

    Attributes:
        at (str)
        element (str)
        force (str)
        name (Optional[str])
    """

    at: str
    element: str
    force: str
    name: Optional[str]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('at', 'at'), ('element', 'element'), ('force', 'force'), ('name', 'name'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Force:
        return cls(
            at=d['at'],
            element=d['element'],
            force=d['force'],
            name=d['name'],
        )


@dataclass(frozen=True)
class Mass(Record):
    """An item of `elements.masses[]` in the JSON.

    Attributes:
        at (str)
        coordinate (str): The coordinate it moves with, and the place as typed (`theta2`,
            `n*theta2`).
        kind (str): `mass` or `inertia`.
        name (Optional[str])
        value (str): As typed.
    """

    at: str
    coordinate: str
    kind: str
    name: Optional[str]
    value: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('at', 'at'), ('coordinate', 'coordinate'), ('kind', 'kind'), ('name', 'name'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Mass:
        return cls(
            at=d['at'],
            coordinate=d['coordinate'],
            kind=d['kind'],
            name=d['name'],
            value=d['value'],
        )


@dataclass(frozen=True)
class Elements(Record):
    """The value of `elements` in the JSON.

    Attributes:
        base_motions (List[str]): The moving grounds (base-motion parameters), in order of
            use.
        dampers (List[Connector])
        forces (List[Force])
        masses (List[Mass])
        springs (List[Connector])
    """

    base_motions: List[str]
    dampers: List[Connector]
    forces: List[Force]
    masses: List[Mass]
    springs: List[Connector]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('base_motions', 'base_motions'), ('dampers', 'dampers'), ('forces', 'forces'), ('masses', 'masses'), ('springs', 'springs'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Elements:
        return cls(
            base_motions=d['base_motions'],
            dampers=[Connector._from_json(x) for x in d['dampers']],
            forces=[Force._from_json(x) for x in d['forces']],
            masses=[Mass._from_json(x) for x in d['masses']],
            springs=[Connector._from_json(x) for x in d['springs']],
        )


@dataclass(frozen=True)
class Energies(Record):
    """The value of `energies` in the JSON.

    Attributes:
        dissipation (Optional[str]): D as typed, null when there is none.
        forces (List[Optional[str]]): The generalised forces as typed, one per coordinate
            (null where none is given).
        kinetic (str): T as typed.
        potential (str): U as typed.
    """

    dissipation: Optional[str]
    forces: List[Optional[str]]
    kinetic: str
    potential: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('dissipation', 'dissipation'), ('forces', 'forces'), ('kinetic', 'kinetic'), ('potential', 'potential'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Energies:
        return cls(
            dissipation=d['dissipation'],
            forces=d['forces'],
            kinetic=d['kinetic'],
            potential=d['potential'],
        )


@dataclass(frozen=True)
class Equilibrium(Record):
    """An item of `equilibrium[]` in the JSON.

    Attributes:
        coordinate (str)
        method (str): `origin` (q = 0 makes every dU/dq vanish), `solved` (from dU/dq = 0)
            or `given`.
        numeric (Optional[float]): The position at the parameter values, null when some have
            none.
        value (str): The exact position in the parameters.
    """

    coordinate: str
    method: str
    numeric: Optional[float]
    value: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('coordinate', 'coordinate'), ('method', 'method'), ('numeric', 'numeric'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Equilibrium:
        return cls(
            coordinate=d['coordinate'],
            method=d['method'],
            numeric=d['numeric'],
            value=d['value'],
        )


@dataclass(frozen=True)
class FreeModalExact(Record):
    """A mode's free-response coefficients, exactly.

    Attributes:
        a (str): a_r = q_r(0).
        b (Optional[str]): b_r (q'_r(0)/omega_r, or q'_r(0) for a rigid-body mode); null
            where the mode is damped or diverges.
        mode (int): 1-based.
    """

    a: str
    b: Optional[str]
    mode: int
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('a', 'a'), ('b', 'b'), ('mode', 'mode'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> FreeModalExact:
        return cls(
            a=d['a'],
            b=d['b'],
            mode=d['mode'],
        )


@dataclass(frozen=True)
class FreeMode(Record):
    """An item of `free_response.modes[]` in the JSON.

    Attributes:
        a (float)
        a_exact (Optional[str])
        b (float)
        b_exact (Optional[str])
        damped_rad_per_s (Optional[float]): The damped frequency omega_d (rad/s) of a damped
            mode; null otherwise.
        mode (int): 1-based.
        motion (str): `oscillating` (a cos(omega t) + b sin(omega t)), `rigid` (a + b t),
            `diverging` (a cosh(s t) + b sinh(s t)) or `damped` (e^(-zeta omega t) (a
            cos(omega_d t) + b sin(omega_d t))).
        rate (Optional[float]): omega (rad/s) for an oscillating or damped mode, the growth
            rate s (1/s) for a diverging one, null for a rigid-body mode.
    """

    a: float
    a_exact: Optional[str]
    b: float
    b_exact: Optional[str]
    damped_rad_per_s: Optional[float]
    mode: int
    motion: str
    rate: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('a', 'a'), ('a_exact', 'a_exact'), ('b', 'b'), ('b_exact', 'b_exact'), ('damped_rad_per_s', 'damped_rad_per_s'), ('mode', 'mode'), ('motion', 'motion'), ('rate', 'rate'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> FreeMode:
        return cls(
            a=d['a'],
            a_exact=d['a_exact'],
            b=d['b'],
            b_exact=d['b_exact'],
            damped_rad_per_s=d['damped_rad_per_s'],
            mode=d['mode'],
            motion=d['motion'],
            rate=d['rate'],
        )


@dataclass(frozen=True)
class FreeResponse(Record):
    """The value of `free_response` in the JSON.

    Attributes:
        displacements (List[str]): x(0) per coordinate, exactly in SI units.
        exact_at_values (bool): The exact forms are at the parameter values (false: in the
            parameters).
        expression (Optional[List[str]]): x_i(t) per coordinate, exactly (in `t`); null
            unless every mode is exact and undamped.
        modal_exact (Optional[List[FreeModalExact]]): a_r = q_r(0) and b_r exactly, one per
            mode in the order of `mode_shapes.exact`, where every mode is exact (with or
            without values); null otherwise.
        modes (List[FreeMode]): One per mode, in the order of `mode_shapes.modes`; empty
            without numbers.
        residual (Optional[float]): The modal sum at t = 0 against x(0) and x'(0): the
            largest difference relative to the largest initial value; null without numbers.
        velocities (List[str]): x'(0) per coordinate, exactly in SI units.
    """

    displacements: List[str]
    exact_at_values: bool
    expression: Optional[List[str]]
    modal_exact: Optional[List[FreeModalExact]]
    modes: List[FreeMode]
    residual: Optional[float]
    velocities: List[str]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('displacements', 'displacements'), ('exact_at_values', 'exact_at_values'), ('expression', 'expression'), ('modal_exact', 'modal_exact'), ('modes', 'modes'), ('residual', 'residual'), ('velocities', 'velocities'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> FreeResponse:
        return cls(
            displacements=d['displacements'],
            exact_at_values=d['exact_at_values'],
            expression=d['expression'],
            modal_exact=_optional(d['modal_exact'], lambda v: [FreeModalExact._from_json(x) for x in v]),
            modes=[FreeMode._from_json(x) for x in d['modes']],
            residual=d['residual'],
            velocities=d['velocities'],
        )


@dataclass(frozen=True)
class Lagrange(Record):
    """An item of `lagrange[]` in the JSON.

    Attributes:
        Q (str)
        coordinate (str)
        dD_dqdot (str)
        dT_dq (str)
        dT_dqdot (str)
        dU_dq (str)
        d_dt_dT_dqdot (str)
        equation (str): `lhs = Q`.
    """

    Q: str
    coordinate: str
    dD_dqdot: str
    dT_dq: str
    dT_dqdot: str
    dU_dq: str
    d_dt_dT_dqdot: str
    equation: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('Q', 'Q'), ('coordinate', 'coordinate'), ('dD_dqdot', 'dD_dqdot'), ('dT_dq', 'dT_dq'), ('dT_dqdot', 'dT_dqdot'), ('dU_dq', 'dU_dq'), ('d_dt_dT_dqdot', 'd_dt_dT_dqdot'), ('equation', 'equation'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Lagrange:
        return cls(
            Q=d['Q'],
            coordinate=d['coordinate'],
            dD_dqdot=d['dD_dqdot'],
            dT_dq=d['dT_dq'],
            dT_dqdot=d['dT_dqdot'],
            dU_dq=d['dU_dq'],
            d_dt_dT_dqdot=d['d_dt_dT_dqdot'],
            equation=d['equation'],
        )


@dataclass(frozen=True)
class Iterate(Record):
    """An item of `matrix_iteration.runs[].iterations[]` in the JSON.

    Attributes:
        estimate (Optional[str]): omega^2 from this iterate, exactly.
        estimate_value (Optional[float])
        factor (Optional[str])
        product (Optional[List[str]]): D u exactly; null for a numeric iteration.
        vector (Optional[List[str]])
        vector_value (Optional[List[float]]): The normalised iterate in numbers; null when a
            parameter has no value.
    """

    estimate: Optional[str]
    estimate_value: Optional[float]
    factor: Optional[str]
    product: Optional[List[str]]
    vector: Optional[List[str]]
    vector_value: Optional[List[float]]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('estimate', 'estimate'), ('estimate_value', 'estimate_value'), ('factor', 'factor'), ('product', 'product'), ('vector', 'vector'), ('vector_value', 'vector_value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Iterate:
        return cls(
            estimate=d['estimate'],
            estimate_value=d['estimate_value'],
            factor=d['factor'],
            product=d['product'],
            vector=d['vector'],
            vector_value=d['vector_value'],
        )


@dataclass(frozen=True)
class Run(Record):
    """An item of `matrix_iteration.runs[]` in the JSON.

    Attributes:
        determinant_method_omega_squared (Optional[float])
        hz (Optional[float])
        iterations (List[Iterate])
        mode (int): The mode it converges to, counted from the lowest (1-based).
        mode_cosine (Optional[float]): The M-cosine between the last iterate and the mode
            (1: the mode itself).
        mode_shape (Optional[List[float]]): The last iterate scaled to its largest
            component.
        omega_squared (Optional[float])
        omega_squared_exact (Optional[str]): The last estimate of omega^2, exactly (fixed
            count) or null.
        rad_per_s (Optional[float])
        relative_error (Optional[float]): (omega_iteration - omega_determinant) /
            omega_determinant, signed.
        sweeping_matrix (Optional[List[List[str]]]): The sweeping matrix used, exactly; null
            for the first mode or a numeric sweep.
        sweeping_matrix_values (Optional[List[List[float]]]): The sweeping matrix used, in
            numbers; null for the first mode.
    """

    determinant_method_omega_squared: Optional[float]
    hz: Optional[float]
    iterations: List[Iterate]
    mode: int
    mode_cosine: Optional[float]
    mode_shape: Optional[List[float]]
    omega_squared: Optional[float]
    omega_squared_exact: Optional[str]
    rad_per_s: Optional[float]
    relative_error: Optional[float]
    sweeping_matrix: Optional[List[List[str]]]
    sweeping_matrix_values: Optional[List[List[float]]]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('determinant_method_omega_squared', 'determinant_method_omega_squared'), ('hz', 'hz'), ('iterations', 'iterations'), ('mode', 'mode'), ('mode_cosine', 'mode_cosine'), ('mode_shape', 'mode_shape'), ('omega_squared', 'omega_squared'), ('omega_squared_exact', 'omega_squared_exact'), ('rad_per_s', 'rad_per_s'), ('relative_error', 'relative_error'), ('sweeping_matrix', 'sweeping_matrix'), ('sweeping_matrix_values', 'sweeping_matrix_values'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Run:
        return cls(
            determinant_method_omega_squared=d['determinant_method_omega_squared'],
            hz=d['hz'],
            iterations=[Iterate._from_json(x) for x in d['iterations']],
            mode=d['mode'],
            mode_cosine=d['mode_cosine'],
            mode_shape=d['mode_shape'],
            omega_squared=d['omega_squared'],
            omega_squared_exact=d['omega_squared_exact'],
            rad_per_s=d['rad_per_s'],
            relative_error=d['relative_error'],
            sweeping_matrix=d['sweeping_matrix'],
            sweeping_matrix_values=d['sweeping_matrix_values'],
        )


@dataclass(frozen=True)
class Iteration(Record):
    """The value of `matrix_iteration` in the JSON.

    Attributes:
        dynamic_matrix (List[List[str]])
        fixed_iterations (Optional[int]): The fixed number of iterations; null when
            iterating to a tolerance.
        operator (str): The operator iterated, as used: `D = a M`, `D = K^-1 M`, `D^-1 =
            M^-1 K`, `D = (K + s M)^-1 M`.
        runs (List[Run])
        shift (Optional[str])
        singular_stiffness (bool)
        start (List[str])
        tolerance (Optional[float]): The tolerance iterated to; null for a fixed number of
            iterations.
        with_values (bool): D has the parameter values substituted (exact numbers).
    """

    dynamic_matrix: List[List[str]]
    fixed_iterations: Optional[int]
    operator: str
    runs: List[Run]
    shift: Optional[str]
    singular_stiffness: bool
    start: List[str]
    tolerance: Optional[float]
    with_values: bool
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('dynamic_matrix', 'dynamic_matrix'), ('fixed_iterations', 'fixed_iterations'), ('operator', 'operator'), ('runs', 'runs'), ('shift', 'shift'), ('singular_stiffness', 'singular_stiffness'), ('start', 'start'), ('tolerance', 'tolerance'), ('with_values', 'with_values'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Iteration:
        return cls(
            dynamic_matrix=d['dynamic_matrix'],
            fixed_iterations=d['fixed_iterations'],
            operator=d['operator'],
            runs=[Run._from_json(x) for x in d['runs']],
            shift=d['shift'],
            singular_stiffness=d['singular_stiffness'],
            start=d['start'],
            tolerance=d['tolerance'],
            with_values=d['with_values'],
        )


@dataclass(frozen=True)
class ModalForces(Record):
    """The value of `modal_forces` in the JSON.

    Attributes:
        exact (Optional[List[str]]): Phi^T f with the exact modes, in the parameters; null
            unless every mode is exact.
        values (Optional[List[str]]): Phi^T f with Phi the numeric modes
            (`mode_shapes.modes`), coefficients to 6 significant figures; null without
            numeric modes.
    """

    exact: Optional[List[str]]
    values: Optional[List[str]]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('exact', 'exact'), ('values', 'values'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> ModalForces:
        return cls(
            exact=d['exact'],
            values=d['values'],
        )


@dataclass(frozen=True)
class ModeRow(Record):
    """An item of `mode_shapes.at_outputs[]` in the JSON.

    Attributes:
        coordinate (str)
        values (List[float]): The component of each mode at the coordinate, in the order of
            the modes.
    """

    coordinate: str
    values: List[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('coordinate', 'coordinate'), ('values', 'values'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> ModeRow:
        return cls(
            coordinate=d['coordinate'],
            values=d['values'],
        )


@dataclass(frozen=True)
class Node(Record):
    """An item of `mode_shapes.nodes[][]` in the JSON.

    Attributes:
        after (Optional[int]): Along a chain: the node lies between this coordinate
            (1-based) and the next.
        fraction (Optional[float]): How far from `after` towards the next, 0 to 1 (0: the
            coordinate itself is still).
        position (Optional[float]): For a bar in bounce and pitch: the node's distance x
            from the reference point, where the displacement y + x theta vanishes; null for
            a pure translation.
    """

    after: Optional[int]
    fraction: Optional[float]
    position: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('after', 'after'), ('fraction', 'fraction'), ('position', 'position'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Node:
        return cls(
            after=d['after'],
            fraction=d['fraction'],
            position=d['position'],
        )


@dataclass(frozen=True)
class ModeShapes(Record):
    """The value of `mode_shapes` in the JSON.

    Attributes:
        at_outputs (Optional[List[ModeRow]]): For a model given by files: each output
            coordinate's row of the modal matrix (one value per mode); null otherwise.
        exact (List[Optional[List[str]]]): Each mode exactly in the parameters, normalised;
            null where it has no closed form.
        exact_value (List[Optional[List[str]]]): Each mode exactly at the parameter values;
            null without values or closed form.
        modes (Optional[List[List[float]]]): The numeric modes, one list per mode; null when
            a parameter has no value.
        nodes (List[Optional[List[Node]]]): The nodes of each numeric mode (a chain, or a
            bar in bounce and pitch); null where nodes are not defined simply or there are
            no numbers.
        normalisation (str): `max` (largest component 1), `first` (first non-zero component
            1) or `mass` (u^T M u = 1).
        unit (List[Optional[List[str]]]): The exact solution of (K - lambda M) X = 0 with
            its first non-zero component 1, before normalisation; null where there is none.
    """

    at_outputs: Optional[List[ModeRow]]
    exact: List[Optional[List[str]]]
    exact_value: List[Optional[List[str]]]
    modes: Optional[List[List[float]]]
    nodes: List[Optional[List[Node]]]
    normalisation: str
    unit: List[Optional[List[str]]]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('at_outputs', 'at_outputs'), ('exact', 'exact'), ('exact_value', 'exact_value'), ('modes', 'modes'), ('nodes', 'nodes'), ('normalisation', 'normalisation'), ('unit', 'unit'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> ModeShapes:
        return cls(
            at_outputs=_optional(d['at_outputs'], lambda v: [ModeRow._from_json(x) for x in v]),
            exact=d['exact'],
            exact_value=d['exact_value'],
            modes=d['modes'],
            nodes=[_optional(x, lambda v: [Node._from_json(x) for x in v]) for x in d['nodes']],
            normalisation=d['normalisation'],
            unit=d['unit'],
        )


@dataclass(frozen=True)
class Frequency(Record):
    """An item of `natural_frequencies[]` in the JSON.

    Attributes:
        exact (Optional[str]): omega in the parameters (`sqrt(k/I)`); null when the root has
            no closed form or the mode is unstable.
        group (Optional[str]): When omega^2 is a number times a ratio of monomials: that
            ratio (`E*I/(L^3*m)`), so that omega = group_coefficient * sqrt(group); null
            otherwise.
        group_coefficient (Optional[float])
        growth_rate (Optional[float]): sqrt(-omega^2) in 1/s for an unstable mode (it grows
            as e^(rate t)); null otherwise.
        hz (Optional[float])
        rad_per_s (Optional[float]): Null without values, and for an unstable mode (omega^2
            < 0), which does not vibrate.
        rpm (Optional[float])
    """

    exact: Optional[str]
    group: Optional[str]
    group_coefficient: Optional[float]
    growth_rate: Optional[float]
    hz: Optional[float]
    rad_per_s: Optional[float]
    rpm: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('exact', 'exact'), ('group', 'group'), ('group_coefficient', 'group_coefficient'), ('growth_rate', 'growth_rate'), ('hz', 'hz'), ('rad_per_s', 'rad_per_s'), ('rpm', 'rpm'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Frequency:
        return cls(
            exact=d['exact'],
            group=d['group'],
            group_coefficient=d['group_coefficient'],
            growth_rate=d['growth_rate'],
            hz=d['hz'],
            rad_per_s=d['rad_per_s'],
            rpm=d['rpm'],
        )


@dataclass(frozen=True)
class NewtonForce(Record):
    """An item of `newton[].forces[]` in the JSON.

    Attributes:
        element (str): The element: its symbol (`k2`) or its kind and number (`spring 3`).
        force (str): Its force (or moment) on the coordinate, signed: `k2*(x2 - x1)`,
            `-k1*x1`.
    """

    element: str
    force: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('element', 'element'), ('force', 'force'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> NewtonForce:
        return cls(
            element=d['element'],
            force=d['force'],
        )


@dataclass(frozen=True)
class Newton(Record):
    """An item of `newton[]` in the JSON.

    Attributes:
        coordinate (str)
        equation (str): Newton's second law, `m1*x1'' = -k1*x1 + k2*(x2 - x1) + f1`;
            rearranged, it is the coordinate's entry of `equations_of_motion`.
        forces (List[NewtonForce])
    """

    coordinate: str
    equation: str
    forces: List[NewtonForce]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('coordinate', 'coordinate'), ('equation', 'equation'), ('forces', 'forces'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Newton:
        return cls(
            coordinate=d['coordinate'],
            equation=d['equation'],
            forces=[NewtonForce._from_json(x) for x in d['forces']],
        )


@dataclass(frozen=True)
class Note(Record):
    """An item of `notes[]` in the JSON.

    Attributes:
        code (str)
        message (str)
        path (str): The JSON key it explains, dotted (`natural_frequencies`,
            `mode_shapes.exact`).
    """

    code: str
    message: str
    path: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('code', 'code'), ('message', 'message'), ('path', 'path'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Note:
        return cls(
            code=d['code'],
            message=d['message'],
            path=d['path'],
        )


@dataclass(frozen=True)
class Speed(Record):
    """The value of `operating_speed` in the JSON.

    Attributes:
        hz (float)
        hz_exact (str): Revolutions per second exactly (`"30"`).
        margin (Optional[float]): |speed - omega| / omega for the nearest mode.
        nearest_mode (Optional[int]): 1-based; null without numbers.
        rad_per_s (float)
        rad_per_s_exact (str): rad/s exactly (`"60*pi"`).
        ratios (Optional[List[Optional[float]]]): Operating speed / natural frequency, per
            mode (null for a rigid-body mode); null when the frequencies have no numbers.
        safe (Optional[bool]): Outside the resonance band of every mode (±20 %).
        text (str): As typed (`"1800 rpm"`).
    """

    hz: float
    hz_exact: str
    margin: Optional[float]
    nearest_mode: Optional[int]
    rad_per_s: float
    rad_per_s_exact: str
    ratios: Optional[List[Optional[float]]]
    safe: Optional[bool]
    text: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('hz', 'hz'), ('hz_exact', 'hz_exact'), ('margin', 'margin'), ('nearest_mode', 'nearest_mode'), ('rad_per_s', 'rad_per_s'), ('rad_per_s_exact', 'rad_per_s_exact'), ('ratios', 'ratios'), ('safe', 'safe'), ('text', 'text'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Speed:
        return cls(
            hz=d['hz'],
            hz_exact=d['hz_exact'],
            margin=d['margin'],
            nearest_mode=d['nearest_mode'],
            rad_per_s=d['rad_per_s'],
            rad_per_s_exact=d['rad_per_s_exact'],
            ratios=d['ratios'],
            safe=d['safe'],
            text=d['text'],
        )


@dataclass(frozen=True)
class Residual(Record):
    """The value of `orthogonality_residual` in the JSON.

    Attributes:
        mass (float): The largest off-diagonal of Phi^T M Phi, relative to its diagonal.
        stiffness (float): The same for Phi^T K Phi.
    """

    mass: float
    stiffness: float
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('mass', 'mass'), ('stiffness', 'stiffness'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Residual:
        return cls(
            mass=d['mass'],
            stiffness=d['stiffness'],
        )


@dataclass(frozen=True)
class Parameter(Record):
    """An item of `parameters[]` in the JSON.

    Attributes:
        declared (bool): False for a symbol used in a value or force without being declared.
        description (Optional[str])
        exact (Optional[str]): The exact SI value, a number (`"1000"`, `"pi/12500"`), null
            without a value.
        expression (Optional[str]): For a parameter defined by an expression of others: that
            expression (`"G*J/L"`).
        name (str)
        numeric (Optional[float])
        si_unit (Optional[str]): The SI unit of `numeric` and `exact` (`"N/m"`), null when
            unknown.
        unit (Optional[str]): The unit as typed (`"kN/m"`), null when none was written.
        value (Optional[str]): As typed (`"2 kg"`, `"G*J/L"`), null when the parameter is
            symbolic.
    """

    declared: bool
    description: Optional[str]
    exact: Optional[str]
    expression: Optional[str]
    name: str
    numeric: Optional[float]
    si_unit: Optional[str]
    unit: Optional[str]
    value: Optional[str]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('declared', 'declared'), ('description', 'description'), ('exact', 'exact'), ('expression', 'expression'), ('name', 'name'), ('numeric', 'numeric'), ('si_unit', 'si_unit'), ('unit', 'unit'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Parameter:
        return cls(
            declared=d['declared'],
            description=d['description'],
            exact=d['exact'],
            expression=d['expression'],
            name=d['name'],
            numeric=d['numeric'],
            si_unit=d['si_unit'],
            unit=d['unit'],
            value=d['value'],
        )


@dataclass(frozen=True)
class Rayleigh(Record):
    """The value of `rayleigh` in the JSON.

    Attributes:
        bound (str): Always `upper`.
        bound_holds (Optional[bool])
        determinant_method (Optional[float])
        mass_form (str): u^T M u.
        omega_squared (str)
        relative_error (Optional[float])
        static_deflection (bool): The trial is the static deflection under the weights m_i
            g.
        stiffness_form (str): u^T K u.
        trial (List[str])
        value (Optional[float])
    """

    bound: str
    bound_holds: Optional[bool]
    determinant_method: Optional[float]
    mass_form: str
    omega_squared: str
    relative_error: Optional[float]
    static_deflection: bool
    stiffness_form: str
    trial: List[str]
    value: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('bound', 'bound'), ('bound_holds', 'bound_holds'), ('determinant_method', 'determinant_method'), ('mass_form', 'mass_form'), ('omega_squared', 'omega_squared'), ('relative_error', 'relative_error'), ('static_deflection', 'static_deflection'), ('stiffness_form', 'stiffness_form'), ('trial', 'trial'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Rayleigh:
        return cls(
            bound=d['bound'],
            bound_holds=d['bound_holds'],
            determinant_method=d['determinant_method'],
            mass_form=d['mass_form'],
            omega_squared=d['omega_squared'],
            relative_error=d['relative_error'],
            static_deflection=d['static_deflection'],
            stiffness_form=d['stiffness_form'],
            trial=d['trial'],
            value=d['value'],
        )


@dataclass(frozen=True)
class Point(Record):
    """An item of `response.amplitudes[].values[]` in the JSON.

    Attributes:
        im (float)
        magnitude (float)
        phase_deg (float): The phase in degrees, in (-180, 180].
        re (float)
    """

    im: float
    magnitude: float
    phase_deg: float
    re: float
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('im', 'im'), ('magnitude', 'magnitude'), ('phase_deg', 'phase_deg'), ('re', 're'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Point:
        return cls(
            im=d['im'],
            magnitude=d['magnitude'],
            phase_deg=d['phase_deg'],
            re=d['re'],
        )


@dataclass(frozen=True)
class Amplitude(Record):
    """An item of `response.amplitudes[]` in the JSON.

    Attributes:
        exact (Optional[str]): X = H F exactly in `omega`; null beyond the closed forms'
            size.
        exact_value (Optional[str])
        output (str)
        values (Optional[List[Optional[Point]]]): At each frequency; null without values.
    """

    exact: Optional[str]
    exact_value: Optional[str]
    output: str
    values: Optional[List[Optional[Point]]]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('exact', 'exact'), ('exact_value', 'exact_value'), ('output', 'output'), ('values', 'values'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Amplitude:
        return cls(
            exact=d['exact'],
            exact_value=d['exact_value'],
            output=d['output'],
            values=_optional(d['values'], lambda v: [_optional(x, lambda v: Point._from_json(v)) for x in v]),
        )


@dataclass(frozen=True)
class AntiResonance(Record):
    """An item of `response.antiresonances[]` in the JSON.

    Attributes:
        coordinate (str)
        hz (Optional[float])
        in_range (bool): Inside the frequencies of the response.
        magnitude (Optional[float]): |H| there (0 undamped).
        omega_squared_exact (Optional[str]): omega^2 exactly (a root of the cofactor of Z,
            undamped); null otherwise.
        rad_per_s (Optional[float])
    """

    coordinate: str
    hz: Optional[float]
    in_range: bool
    magnitude: Optional[float]
    omega_squared_exact: Optional[str]
    rad_per_s: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('coordinate', 'coordinate'), ('hz', 'hz'), ('in_range', 'in_range'), ('magnitude', 'magnitude'), ('omega_squared_exact', 'omega_squared_exact'), ('rad_per_s', 'rad_per_s'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> AntiResonance:
        return cls(
            coordinate=d['coordinate'],
            hz=d['hz'],
            in_range=d['in_range'],
            magnitude=d['magnitude'],
            omega_squared_exact=d['omega_squared_exact'],
            rad_per_s=d['rad_per_s'],
        )


@dataclass(frozen=True)
class Participation(Record):
    """An item of `response.base_excitation[]` in the JSON.

    Attributes:
        effective_masses (Optional[List[float]]): (phi_r^T M iota)^2 / m_r.
        influence (Optional[List[float]]): iota = K^-1 b0: the static motion for a unit base
            displacement.
        influence_exact (Optional[List[str]])
        input (str)
        participation_factors (Optional[List[float]]): Gamma_r = phi_r^T M iota / m_r, with
            the modes of `mode_shapes.modes`.
        participation_factors_exact (Optional[List[str]])
        total_mass (Optional[float]): iota^T M iota, which the effective masses sum to.
    """

    effective_masses: Optional[List[float]]
    influence: Optional[List[float]]
    influence_exact: Optional[List[str]]
    input: str
    participation_factors: Optional[List[float]]
    participation_factors_exact: Optional[List[str]]
    total_mass: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('effective_masses', 'effective_masses'), ('influence', 'influence'), ('influence_exact', 'influence_exact'), ('input', 'input'), ('participation_factors', 'participation_factors'), ('participation_factors_exact', 'participation_factors_exact'), ('total_mass', 'total_mass'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Participation:
        return cls(
            effective_masses=d['effective_masses'],
            influence=d['influence'],
            influence_exact=d['influence_exact'],
            input=d['input'],
            participation_factors=d['participation_factors'],
            participation_factors_exact=d['participation_factors_exact'],
            total_mass=d['total_mass'],
        )


@dataclass(frozen=True)
class Frequencies(Record):
    """The value of `response.frequencies` in the JSON.

    Attributes:
        exact (Optional[List[str]]): The frequencies exactly in rad/s, for a list; null for
            a sweep.
        hz (List[float])
        rad_per_s (List[float])
        spacing (str): `log`, `linear` or `list`.
    """

    exact: Optional[List[str]]
    hz: List[float]
    rad_per_s: List[float]
    spacing: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('exact', 'exact'), ('hz', 'hz'), ('rad_per_s', 'rad_per_s'), ('spacing', 'spacing'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Frequencies:
        return cls(
            exact=d['exact'],
            hz=d['hz'],
            rad_per_s=d['rad_per_s'],
            spacing=d['spacing'],
        )


@dataclass(frozen=True)
class Frf(Record):
    """An item of `response.frf[]` in the JSON.

    Attributes:
        direct (Optional[List[Optional[Point]]]): By the direct route, in the order of
            `frequencies` (null where Z is singular); null when not asked for or without
            values.
        exact (Optional[str]): The closed form in `omega` with `j` the imaginary unit, of
            the damping model used (with modal damping, the modal sum); null beyond the
            closed forms' size.
        exact_value (Optional[str]): The same with the parameter values substituted exactly;
            null without values.
        input (str)
        kind (str): `receptance` (output over a force) or `transmissibility` (over a base
            motion).
        modal (Optional[List[Optional[Point]]]): By the modal route; null when not asked for
            or without values.
        output (str)
    """

    direct: Optional[List[Optional[Point]]]
    exact: Optional[str]
    exact_value: Optional[str]
    input: str
    kind: str
    modal: Optional[List[Optional[Point]]]
    output: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('direct', 'direct'), ('exact', 'exact'), ('exact_value', 'exact_value'), ('input', 'input'), ('kind', 'kind'), ('modal', 'modal'), ('output', 'output'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Frf:
        return cls(
            direct=_optional(d['direct'], lambda v: [_optional(x, lambda v: Point._from_json(v)) for x in v]),
            exact=d['exact'],
            exact_value=d['exact_value'],
            input=d['input'],
            kind=d['kind'],
            modal=_optional(d['modal'], lambda v: [_optional(x, lambda v: Point._from_json(v)) for x in v]),
            output=d['output'],
        )


@dataclass(frozen=True)
class Input(Record):
    """An item of `response.inputs[]` in the JSON.

    Attributes:
        kind (str): `force` (a unit harmonic force on a coordinate) or `base_motion`.
        name (str)
    """

    kind: str
    name: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('kind', 'kind'), ('name', 'name'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Input:
        return cls(
            kind=d['kind'],
            name=d['name'],
        )


@dataclass(frozen=True)
class Modal(Record):
    """The value of `response.modal` in the JSON.

    Attributes:
        damping (List[float]): c_r = phi_r^T C phi_r (or 2 zeta_r omega_r m_r for modal
            damping).
        damping_exact (Optional[List[str]])
        damping_ratio (List[Optional[float]]): zeta_r = c_r / (2 m_r omega_r); null for a
            rigid-body mode.
        mass (List[float]): m_r = phi_r^T M phi_r, with the modes of `mode_shapes.modes`.
        mass_exact (Optional[List[str]]): The same exactly, with the exact modes; null
            unless every mode is exact.
        stiffness (List[float])
        stiffness_exact (Optional[List[str]])
    """

    damping: List[float]
    damping_exact: Optional[List[str]]
    damping_ratio: List[Optional[float]]
    mass: List[float]
    mass_exact: Optional[List[str]]
    stiffness: List[float]
    stiffness_exact: Optional[List[str]]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('damping', 'damping'), ('damping_exact', 'damping_exact'), ('damping_ratio', 'damping_ratio'), ('mass', 'mass'), ('mass_exact', 'mass_exact'), ('stiffness', 'stiffness'), ('stiffness_exact', 'stiffness_exact'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Modal:
        return cls(
            damping=d['damping'],
            damping_exact=d['damping_exact'],
            damping_ratio=d['damping_ratio'],
            mass=d['mass'],
            mass_exact=d['mass_exact'],
            stiffness=d['stiffness'],
            stiffness_exact=d['stiffness_exact'],
        )


@dataclass(frozen=True)
class Peak(Record):
    """An item of `response.peaks[]` in the JSON.

    Attributes:
        bandwidth_rad_per_s (Optional[float])
        damping_ratio_estimate (Optional[float]): (upper - lower) / (2 omega_peak).
        hz (float)
        input (str)
        lower_rad_per_s (Optional[float]): The half-power points (|H| = |H|max/sqrt 2); null
            where the curve does not fall so far.
        magnitude (float)
        mode (Optional[int]): The nearest mode (1-based) and its damping ratio.
        mode_damping_ratio (Optional[float])
        output (str)
        rad_per_s (float)
        upper_rad_per_s (Optional[float])
    """

    bandwidth_rad_per_s: Optional[float]
    damping_ratio_estimate: Optional[float]
    hz: float
    input: str
    lower_rad_per_s: Optional[float]
    magnitude: float
    mode: Optional[int]
    mode_damping_ratio: Optional[float]
    output: str
    rad_per_s: float
    upper_rad_per_s: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('bandwidth_rad_per_s', 'bandwidth_rad_per_s'), ('damping_ratio_estimate', 'damping_ratio_estimate'), ('hz', 'hz'), ('input', 'input'), ('lower_rad_per_s', 'lower_rad_per_s'), ('magnitude', 'magnitude'), ('mode', 'mode'), ('mode_damping_ratio', 'mode_damping_ratio'), ('output', 'output'), ('rad_per_s', 'rad_per_s'), ('upper_rad_per_s', 'upper_rad_per_s'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Peak:
        return cls(
            bandwidth_rad_per_s=d['bandwidth_rad_per_s'],
            damping_ratio_estimate=d['damping_ratio_estimate'],
            hz=d['hz'],
            input=d['input'],
            lower_rad_per_s=d['lower_rad_per_s'],
            magnitude=d['magnitude'],
            mode=d['mode'],
            mode_damping_ratio=d['mode_damping_ratio'],
            output=d['output'],
            rad_per_s=d['rad_per_s'],
            upper_rad_per_s=d['upper_rad_per_s'],
        )


@dataclass(frozen=True)
class TimeResponse(Record):
    """An item of `response.time_response[]` in the JSON.

    Attributes:
        amplitude (Optional[float])
        exact (Optional[str]): x(t) in the problem-file syntax (t the time); null without a
            closed form.
        form (str): x(t) = amplitude sin(w t + phase) for forces written with sin and cos
            (`sin`), or amplitude cos(w t + phase) for the F e^{j w t} of `[response] force`
            (`cos`).
        output (str)
        phase_deg (Optional[float])
    """

    amplitude: Optional[float]
    exact: Optional[str]
    form: str
    output: str
    phase_deg: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('amplitude', 'amplitude'), ('exact', 'exact'), ('form', 'form'), ('output', 'output'), ('phase_deg', 'phase_deg'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> TimeResponse:
        return cls(
            amplitude=d['amplitude'],
            exact=d['exact'],
            form=d['form'],
            output=d['output'],
            phase_deg=d['phase_deg'],
        )


@dataclass(frozen=True)
class Response(Record):
    """The value of `response` in the JSON.

    Attributes:
        agreement (Optional[float]): max |H_direct - H_modal| / |H| over every receptance
            and frequency; null unless both.
        amplitudes (List[Amplitude]): X = H F for the given amplitudes (`[response] force`,
            or the harmonic forces).
        antiresonances (List[AntiResonance])
        base_excitation (List[Participation]): Per base-motion input.
        damping (str): `none`, `proportional`, `modal` or `general`.
        exact_check (Optional[float]): max |H_exact - H_numeric| / |H| at sampled
            frequencies; null without both.
        forcing_frequency_exact (Optional[str]): The forcing frequency of harmonic forces,
            exactly; null for a `[response]` section.
        frequencies (Frequencies)
        frf (List[Frf]): One per output and input, outputs first.
        inputs (List[Input])
        method (str): `direct`, `modal` or `both`.
        modal (Optional[Modal]): The modal masses, stiffnesses and damping; null without
            numeric modes.
        modal_closed_form_verified (Optional[bool]): The modal sum equals the direct closed
            form exactly; null unless both are formed.
        origin (str): `section` (a `[response]` section) or `forces` (harmonic forces in
            `[forces]`).
        outputs (List[str])
        peaks (List[Peak])
        time_response (List[TimeResponse]): The steady state in time at a single forcing
            frequency; empty otherwise.
    """

    agreement: Optional[float]
    amplitudes: List[Amplitude]
    antiresonances: List[AntiResonance]
    base_excitation: List[Participation]
    damping: str
    exact_check: Optional[float]
    forcing_frequency_exact: Optional[str]
    frequencies: Frequencies
    frf: List[Frf]
    inputs: List[Input]
    method: str
    modal: Optional[Modal]
    modal_closed_form_verified: Optional[bool]
    origin: str
    outputs: List[str]
    peaks: List[Peak]
    time_response: List[TimeResponse]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('agreement', 'agreement'), ('amplitudes', 'amplitudes'), ('antiresonances', 'antiresonances'), ('base_excitation', 'base_excitation'), ('damping', 'damping'), ('exact_check', 'exact_check'), ('forcing_frequency_exact', 'forcing_frequency_exact'), ('frequencies', 'frequencies'), ('frf', 'frf'), ('inputs', 'inputs'), ('method', 'method'), ('modal', 'modal'), ('modal_closed_form_verified', 'modal_closed_form_verified'), ('origin', 'origin'), ('outputs', 'outputs'), ('peaks', 'peaks'), ('time_response', 'time_response'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Response:
        return cls(
            agreement=d['agreement'],
            amplitudes=[Amplitude._from_json(x) for x in d['amplitudes']],
            antiresonances=[AntiResonance._from_json(x) for x in d['antiresonances']],
            base_excitation=[Participation._from_json(x) for x in d['base_excitation']],
            damping=d['damping'],
            exact_check=d['exact_check'],
            forcing_frequency_exact=d['forcing_frequency_exact'],
            frequencies=Frequencies._from_json(d['frequencies']),
            frf=[Frf._from_json(x) for x in d['frf']],
            inputs=[Input._from_json(x) for x in d['inputs']],
            method=d['method'],
            modal=_optional(d['modal'], lambda v: Modal._from_json(v)),
            modal_closed_form_verified=d['modal_closed_form_verified'],
            origin=d['origin'],
            outputs=d['outputs'],
            peaks=[Peak._from_json(x) for x in d['peaks']],
            time_response=[TimeResponse._from_json(x) for x in d['time_response']],
        )


@dataclass(frozen=True)
class Quadratic(Record):
    """The value of `second_order_energies` in the JSON.

    Attributes:
        dissipation (str)
        kinetic (str): T, U and D to second order about the equilibrium (their Hessians are
            M, K, C).
        potential (str)
    """

    dissipation: str
    kinetic: str
    potential: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('dissipation', 'dissipation'), ('kinetic', 'kinetic'), ('potential', 'potential'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Quadratic:
        return cls(
            dissipation=d['dissipation'],
            kinetic=d['kinetic'],
            potential=d['potential'],
        )


@dataclass(frozen=True)
class SelfCheck(Record):
    """The value of `self_check` in the JSON.

    Attributes:
        eigen_residual (Optional[float]): max |K u - lambda M u| relative, over the numeric
            modes; null without numbers.
        exact_modes_verified (Optional[bool]): Every exact mode shape satisfies (K - lambda
            M) X = 0 exactly; null without exact modes.
        exact_orthogonal (Optional[bool]): Phi^T M Phi and Phi^T K Phi of the exact modes
            are exactly diagonal; null unless every mode is exact.
        exact_vs_numeric (Optional[float]): The largest relative difference of an exact
            eigenvalue's value and the numeric one.
        orthogonality_mass (Optional[float]): The largest off-diagonal of Phi^T M Phi
            relative to its diagonal.
        orthogonality_stiffness (Optional[float])
    """

    eigen_residual: Optional[float]
    exact_modes_verified: Optional[bool]
    exact_orthogonal: Optional[bool]
    exact_vs_numeric: Optional[float]
    orthogonality_mass: Optional[float]
    orthogonality_stiffness: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('eigen_residual', 'eigen_residual'), ('exact_modes_verified', 'exact_modes_verified'), ('exact_orthogonal', 'exact_orthogonal'), ('exact_vs_numeric', 'exact_vs_numeric'), ('orthogonality_mass', 'orthogonality_mass'), ('orthogonality_stiffness', 'orthogonality_stiffness'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> SelfCheck:
        return cls(
            eigen_residual=d['eigen_residual'],
            exact_modes_verified=d['exact_modes_verified'],
            exact_orthogonal=d['exact_orthogonal'],
            exact_vs_numeric=d['exact_vs_numeric'],
            orthogonality_mass=d['orthogonality_mass'],
            orthogonality_stiffness=d['orthogonality_stiffness'],
        )


@dataclass(frozen=True)
class Check(Record):
    """An item of `sparse.response.checks[]` in the JSON.

    Attributes:
        difference (Optional[float]): max |H_modal - H_direct| / |H_direct| at this
            frequency.
        direct (List[Optional[Point]])
        hz (float)
        modal (List[Optional[Point]]): Per receptance, in the order of `response.frf`.
        modal_modes_only (Optional[List[Optional[Point]]]): With the residual flexibility:
            the modal sum without it; null otherwise.
        rad_per_s (float)
    """

    difference: Optional[float]
    direct: List[Optional[Point]]
    hz: float
    modal: List[Optional[Point]]
    modal_modes_only: Optional[List[Optional[Point]]]
    rad_per_s: float
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('difference', 'difference'), ('direct', 'direct'), ('hz', 'hz'), ('modal', 'modal'), ('modal_modes_only', 'modal_modes_only'), ('rad_per_s', 'rad_per_s'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Check:
        return cls(
            difference=d['difference'],
            direct=[_optional(x, lambda v: Point._from_json(v)) for x in d['direct']],
            hz=d['hz'],
            modal=[_optional(x, lambda v: Point._from_json(v)) for x in d['modal']],
            modal_modes_only=_optional(d['modal_modes_only'], lambda v: [_optional(x, lambda v: Point._from_json(v)) for x in v]),
            rad_per_s=d['rad_per_s'],
        )


@dataclass(frozen=True)
class SparseResponse(Record):
    """The value of `sparse.response` in the JSON.

    Attributes:
        checks (List[Check]): The modal route against the direct route at check frequencies.
        damping_coupling (Optional[float]): The largest off-diagonal of Phi^T C Phi relative
            to its diagonal, which the modal route leaves out; null without a damping
            matrix.
        direct_unavailable (bool): Modal damping without a damping matrix: the direct route
            is not computed.
        modes_summed (int)
        residual (Optional[List[float]]): The static correction per receptance (in the order
            of `response.frf`); null unless asked.
        residual_flexibility (bool): Whether the residual flexibility of the modes left out
            is added.
    """

    checks: List[Check]
    damping_coupling: Optional[float]
    direct_unavailable: bool
    modes_summed: int
    residual: Optional[List[float]]
    residual_flexibility: bool
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('checks', 'checks'), ('damping_coupling', 'damping_coupling'), ('direct_unavailable', 'direct_unavailable'), ('modes_summed', 'modes_summed'), ('residual', 'residual'), ('residual_flexibility', 'residual_flexibility'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> SparseResponse:
        return cls(
            checks=[Check._from_json(x) for x in d['checks']],
            damping_coupling=d['damping_coupling'],
            direct_unavailable=d['direct_unavailable'],
            modes_summed=d['modes_summed'],
            residual=d['residual'],
            residual_flexibility=d['residual_flexibility'],
        )


@dataclass(frozen=True)
class Sparse(Record):
    """What the JSON adds for a model given by files (`sparse`).

    Attributes:
        basis_size (int)
        block_size (int)
        damping_entries (Optional[int])
        damping_file (Optional[str])
        dof (int): Degrees of freedom.
        factor_entries (int): Entries of the LDL^T factor of K - sigma M.
        mass_entries (int): Stored entries (the lower triangle) of M, K and C.
        mass_file (str): The files as written in the problem file.
        method (str): `shift-invert block Lanczos` or `dense` (a model too small for
            Lanczos).
        modes_requested (int)
        residuals (List[float]): ||K phi - lambda M phi|| / ||K phi|| per mode.
        response (Optional[SparseResponse]): The response's modal route: how many modes it
            sums, and its check.
        restarts (int)
        shift (float): sigma in (rad/s)^2: the modes found are those nearest it.
        shift_given (bool): Whether `[solve] shift` gave it (else just below zero: the
            lowest modes).
        solves (int): Applications of (K - sigma M)^-1 M.
        stiffness_entries (int)
        stiffness_file (str)
    """

    basis_size: int
    block_size: int
    damping_entries: Optional[int]
    damping_file: Optional[str]
    dof: int
    factor_entries: int
    mass_entries: int
    mass_file: str
    method: str
    modes_requested: int
    residuals: List[float]
    response: Optional[SparseResponse]
    restarts: int
    shift: float
    shift_given: bool
    solves: int
    stiffness_entries: int
    stiffness_file: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('basis_size', 'basis_size'), ('block_size', 'block_size'), ('damping_entries', 'damping_entries'), ('damping_file', 'damping_file'), ('dof', 'dof'), ('factor_entries', 'factor_entries'), ('mass_entries', 'mass_entries'), ('mass_file', 'mass_file'), ('method', 'method'), ('modes_requested', 'modes_requested'), ('residuals', 'residuals'), ('response', 'response'), ('restarts', 'restarts'), ('shift', 'shift'), ('shift_given', 'shift_given'), ('solves', 'solves'), ('stiffness_entries', 'stiffness_entries'), ('stiffness_file', 'stiffness_file'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Sparse:
        return cls(
            basis_size=d['basis_size'],
            block_size=d['block_size'],
            damping_entries=d['damping_entries'],
            damping_file=d['damping_file'],
            dof=d['dof'],
            factor_entries=d['factor_entries'],
            mass_entries=d['mass_entries'],
            mass_file=d['mass_file'],
            method=d['method'],
            modes_requested=d['modes_requested'],
            residuals=d['residuals'],
            response=_optional(d['response'], lambda v: SparseResponse._from_json(v)),
            restarts=d['restarts'],
            shift=d['shift'],
            shift_given=d['shift_given'],
            solves=d['solves'],
            stiffness_entries=d['stiffness_entries'],
            stiffness_file=d['stiffness_file'],
        )


@dataclass(frozen=True)
class Stability(Record):
    """The value of `stability` in the JSON.

    Attributes:
        basis (str): `numbers` (decided at the values), `proven` (K is positive semi-
            definite for every positive value of the parameters), `proven_unstable`, or
            `undecided`.
        growing_damped_modes (List[int]): 1-based entries of `damping.modes` that grow
            (negative damping).
        stable (Optional[bool]): Whether the equilibrium is stable; null when it depends on
            the parameter values.
        unstable_modes (List[int]): 1-based modes with omega^2 < 0 (they diverge).
    """

    basis: str
    growing_damped_modes: List[int]
    stable: Optional[bool]
    unstable_modes: List[int]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('basis', 'basis'), ('growing_damped_modes', 'growing_damped_modes'), ('stable', 'stable'), ('unstable_modes', 'unstable_modes'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Stability:
        return cls(
            basis=d['basis'],
            growing_damped_modes=d['growing_damped_modes'],
            stable=d['stable'],
            unstable_modes=d['unstable_modes'],
        )


@dataclass(frozen=True)
class Whirling(Record):
    """The value of `whirling` in the JSON.

    Attributes:
        bound (str): Always `upper` (the energy method).
        bound_holds (Optional[bool])
        deflections (List[str]): The static deflections `y = [a]{m g}`.
        determinant_method (Optional[float])
        dunkerley (Dunkerley): Dunkerley's estimate for the same shaft.
        omega_squared (str): The energy method's omega^2 = g sum m y / sum m y^2 (an upper
            bound).
        relative_error (Optional[float])
        sum_my (str): sum m_i y_i and sum m_i y_i^2.
        sum_my2 (str)
        value (Optional[float])
    """

    bound: str
    bound_holds: Optional[bool]
    deflections: List[str]
    determinant_method: Optional[float]
    dunkerley: Dunkerley
    omega_squared: str
    relative_error: Optional[float]
    sum_my: str
    sum_my2: str
    value: Optional[float]
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('bound', 'bound'), ('bound_holds', 'bound_holds'), ('deflections', 'deflections'), ('determinant_method', 'determinant_method'), ('dunkerley', 'dunkerley'), ('omega_squared', 'omega_squared'), ('relative_error', 'relative_error'), ('sum_my', 'sum_my'), ('sum_my2', 'sum_my2'), ('value', 'value'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Whirling:
        return cls(
            bound=d['bound'],
            bound_holds=d['bound_holds'],
            deflections=d['deflections'],
            determinant_method=d['determinant_method'],
            dunkerley=Dunkerley._from_json(d['dunkerley']),
            omega_squared=d['omega_squared'],
            relative_error=d['relative_error'],
            sum_my=d['sum_my'],
            sum_my2=d['sum_my2'],
            value=d['value'],
        )


@dataclass(frozen=True)
class MatrixEntry(Record):
    """An item of `parts[].entries[]` in the JSON.

    Attributes:
        col (int)
        diagnosis (List[str]): Diagnosis codes (README.md lists them).
        expected (str): The expected value, in the problem-file syntax (scaled like the
            student's for a mode shape); empty when there is none.
        given (str): The entry as the student wrote it; empty for a missing one.
        row (int)
        verdict (str)
    """

    col: int
    diagnosis: List[str]
    expected: str
    given: str
    row: int
    verdict: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('col', 'col'), ('diagnosis', 'diagnosis'), ('expected', 'expected'), ('given', 'given'), ('row', 'row'), ('verdict', 'verdict'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> MatrixEntry:
        return cls(
            col=d['col'],
            diagnosis=d['diagnosis'],
            expected=d['expected'],
            given=d['given'],
            row=d['row'],
            verdict=d['verdict'],
        )


@dataclass(frozen=True)
class EquationEntry(Record):
    """An item of `parts[].entries[]` in the JSON.

    Attributes:
        diagnosis (List[str]): Diagnosis codes (README.md lists them).
        equation (int)
        expected (str): The expected value, in the problem-file syntax (scaled like the
            student's for a mode shape); empty when there is none.
        given (str): The entry as the student wrote it; empty for a missing one.
        verdict (str)
    """

    diagnosis: List[str]
    equation: int
    expected: str
    given: str
    verdict: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('diagnosis', 'diagnosis'), ('equation', 'equation'), ('expected', 'expected'), ('given', 'given'), ('verdict', 'verdict'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> EquationEntry:
        return cls(
            diagnosis=d['diagnosis'],
            equation=d['equation'],
            expected=d['expected'],
            given=d['given'],
            verdict=d['verdict'],
        )


@dataclass(frozen=True)
class StepEntry(Record):
    """An item of `parts[].entries[]` in the JSON.

    Attributes:
        coordinate (str)
        diagnosis (List[str]): Diagnosis codes (README.md lists them).
        equation (int)
        expected (str): The expected value, in the problem-file syntax (scaled like the
            student's for a mode shape); empty when there is none.
        given (str): The entry as the student wrote it; empty for a missing one.
        step (str)
        verdict (str)
    """

    coordinate: str
    diagnosis: List[str]
    equation: int
    expected: str
    given: str
    step: str
    verdict: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('coordinate', 'coordinate'), ('diagnosis', 'diagnosis'), ('equation', 'equation'), ('expected', 'expected'), ('given', 'given'), ('step', 'step'), ('verdict', 'verdict'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> StepEntry:
        return cls(
            coordinate=d['coordinate'],
            diagnosis=d['diagnosis'],
            equation=d['equation'],
            expected=d['expected'],
            given=d['given'],
            step=d['step'],
            verdict=d['verdict'],
        )


@dataclass(frozen=True)
class ModeEntry(Record):
    """An item of `parts[].entries[]` in the JSON.

    Attributes:
        diagnosis (List[str]): Diagnosis codes (README.md lists them).
        expected (str): The expected value, in the problem-file syntax (scaled like the
            student's for a mode shape); empty when there is none.
        given (str): The entry as the student wrote it; empty for a missing one.
        mode (int)
        verdict (str)
    """

    diagnosis: List[str]
    expected: str
    given: str
    mode: int
    verdict: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('diagnosis', 'diagnosis'), ('expected', 'expected'), ('given', 'given'), ('mode', 'mode'), ('verdict', 'verdict'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> ModeEntry:
        return cls(
            diagnosis=d['diagnosis'],
            expected=d['expected'],
            given=d['given'],
            mode=d['mode'],
            verdict=d['verdict'],
        )


def _entry(d: Dict[str, Any]) -> Entry:
    """An entry of a marked part, as the variant its keys say."""
    keys = set(d)
    if keys <= {'coordinate', 'diagnosis', 'equation', 'expected', 'given', 'step', 'verdict'} and keys >= {'coordinate', 'diagnosis', 'equation', 'expected', 'given', 'step', 'verdict'}:
        return StepEntry._from_json(d)
    if keys <= {'col', 'diagnosis', 'expected', 'given', 'row', 'verdict'} and keys >= {'col', 'diagnosis', 'expected', 'given', 'row', 'verdict'}:
        return MatrixEntry._from_json(d)
    if keys <= {'diagnosis', 'equation', 'expected', 'given', 'verdict'} and keys >= {'diagnosis', 'equation', 'expected', 'given', 'verdict'}:
        return EquationEntry._from_json(d)
    if keys <= {'diagnosis', 'expected', 'given', 'mode', 'verdict'} and keys >= {'diagnosis', 'expected', 'given', 'mode', 'verdict'}:
        return ModeEntry._from_json(d)
    raise ValueError(f"an entry with the keys {sorted(keys)}")


Entry = Union[MatrixEntry, EquationEntry, StepEntry, ModeEntry]


@dataclass(frozen=True)
class Part(Record):
    """An item of `parts[]` in the JSON.

    Attributes:
        diagnosis (List[str])
        entries (List[Entry])
        feedback (List[str])
        marked (bool): Whether the marking scheme marks this part (it counts in the total).
        marks (float)
        max (float)
        part (str)
        verdict (str)
    """

    diagnosis: List[str]
    entries: List[Entry]
    feedback: List[str]
    marked: bool
    marks: float
    max: float
    part: str
    verdict: str
    _keys: ClassVar[Tuple[Tuple[str, str], ...]] = (('diagnosis', 'diagnosis'), ('entries', 'entries'), ('feedback', 'feedback'), ('marked', 'marked'), ('marks', 'marks'), ('max', 'max'), ('part', 'part'), ('verdict', 'verdict'),)

    @classmethod
    def _from_json(cls, d: Dict[str, Any]) -> Part:
        return cls(
            diagnosis=d['diagnosis'],
            entries=[_entry(x) for x in d['entries']],
            feedback=d['feedback'],
            marked=d['marked'],
            marks=d['marks'],
            max=d['max'],
            part=d['part'],
            verdict=d['verdict'],
        )


class SolutionFields(Document):
    """The worked solution of a problem, as `mdof solve FILE --format json` writes it. Exact
    values are strings in the problem-file syntax; null means not available for this problem
    (see `notes`), never NaN.

    Every key of the JSON is a property of the same name, typed and documented
    from the JSON Schema; ``to_dict()`` gives the JSON itself.
    """

    @property
    def beam(self) -> Optional[Beam]:
        """The beam model, for `[beam]` input; null otherwise."""
        return self._key('beam', lambda v: _optional(v, lambda v: Beam._from_json(v)))

    @property
    def characteristic_polynomial(self) -> Optional[Characteristic]:
        """The key `characteristic_polynomial` of the JSON."""
        return self._key('characteristic_polynomial', lambda v: _optional(v, lambda v: Characteristic._from_json(v)))

    @property
    def coordinates(self) -> List[str]:
        """The key `coordinates` of the JSON."""
        return self._key('coordinates')

    @property
    def damping(self) -> Optional[Damping]:
        """Damped free vibration, when the damping is not zero; null otherwise."""
        return self._key('damping', lambda v: _optional(v, lambda v: Damping._from_json(v)))

    @property
    def damping_influence(self) -> Optional[List[Influence]]:
        """The damping influence coefficients, one entry per column of C, for `[elements]`
        input with dampers; null otherwise."""
        return self._key('damping_influence', lambda v: _optional(v, lambda v: [Influence._from_json(x) for x in v]))

    @property
    def damping_matrix(self) -> List[List[str]]:
        """The key `damping_matrix` of the JSON."""
        return self._key('damping_matrix')

    @property
    def description(self) -> Optional[str]:
        """The key `description` of the JSON."""
        return self._key('description')

    @property
    def dunkerley(self) -> Optional[Dunkerley]:
        """The key `dunkerley` of the JSON."""
        return self._key('dunkerley', lambda v: _optional(v, lambda v: Dunkerley._from_json(v)))

    @property
    def eigenvalues(self) -> List[Eigenvalue]:
        """One per mode, in ascending order."""
        return self._key('eigenvalues', lambda v: [Eigenvalue._from_json(x) for x in v])

    @property
    def elements(self) -> Optional[Elements]:
        """The element network as given, for `[elements]` input; null otherwise."""
        return self._key('elements', lambda v: _optional(v, lambda v: Elements._from_json(v)))

    @property
    def energies(self) -> Optional[Energies]:
        """The energies and forces as typed (for `[elements]`: as the elements imply them, as
        Lagrange's equation takes them); null for matrix and beam input."""
        return self._key('energies', lambda v: _optional(v, lambda v: Energies._from_json(v)))

    @property
    def equations_of_motion(self) -> List[str]:
        """`lhs = rhs` per coordinate, in the problem-file syntax."""
        return self._key('equations_of_motion')

    @property
    def equilibrium(self) -> Optional[List[Equilibrium]]:
        """The static equilibrium, in coordinate order; null for matrix and beam input."""
        return self._key('equilibrium', lambda v: _optional(v, lambda v: [Equilibrium._from_json(x) for x in v]))

    @property
    def flexibility_matrix(self) -> Optional[List[List[str]]]:
        """The flexibility matrix, where the problem gives one or is a beam; null otherwise."""
        return self._key('flexibility_matrix')

    @property
    def forces(self) -> List[str]:
        """The key `forces` of the JSON."""
        return self._key('forces')

    @property
    def free_response(self) -> Optional[FreeResponse]:
        """The free response from the initial conditions of `[initial]`; null otherwise."""
        return self._key('free_response', lambda v: _optional(v, lambda v: FreeResponse._from_json(v)))

    @property
    def lagrange(self) -> Optional[List[Lagrange]]:
        """Lagrange's equation term by term, per coordinate; null for matrix and beam input."""
        return self._key('lagrange', lambda v: _optional(v, lambda v: [Lagrange._from_json(x) for x in v]))

    @property
    def mass_matrix(self) -> List[List[str]]:
        """The key `mass_matrix` of the JSON."""
        return self._key('mass_matrix')

    @property
    def matrix_iteration(self) -> Optional[Iteration]:
        """The key `matrix_iteration` of the JSON."""
        return self._key('matrix_iteration', lambda v: _optional(v, lambda v: Iteration._from_json(v)))

    @property
    def modal_equations(self) -> Optional[List[str]]:
        """`M_r*p_r'' + K_r*p_r = F_r` per mode; null without exact or numeric modes."""
        return self._key('modal_equations')

    @property
    def modal_forces(self) -> Optional[ModalForces]:
        """The key `modal_forces` of the JSON."""
        return self._key('modal_forces', lambda v: _optional(v, lambda v: ModalForces._from_json(v)))

    @property
    def modal_mass(self) -> Optional[List[float]]:
        """The diagonal of Phi^T M Phi with the numeric modes; null without numbers."""
        return self._key('modal_mass')

    @property
    def modal_mass_exact(self) -> Optional[List[str]]:
        """The diagonal of Phi^T M Phi with the exact modes; null unless every mode is exact."""
        return self._key('modal_mass_exact')

    @property
    def modal_stiffness(self) -> Optional[List[float]]:
        """The key `modal_stiffness` of the JSON."""
        return self._key('modal_stiffness')

    @property
    def modal_stiffness_exact(self) -> Optional[List[str]]:
        """The key `modal_stiffness_exact` of the JSON."""
        return self._key('modal_stiffness_exact')

    @property
    def mode_shapes(self) -> Optional[ModeShapes]:
        """The key `mode_shapes` of the JSON."""
        return self._key('mode_shapes', lambda v: _optional(v, lambda v: ModeShapes._from_json(v)))

    @property
    def natural_frequencies(self) -> List[Frequency]:
        """The key `natural_frequencies` of the JSON."""
        return self._key('natural_frequencies', lambda v: [Frequency._from_json(x) for x in v])

    @property
    def newton(self) -> Optional[List[Newton]]:
        """Newton's second law per coordinate, in the order of `coordinates`, for `[elements]`
        input; null otherwise."""
        return self._key('newton', lambda v: _optional(v, lambda v: [Newton._from_json(x) for x in v]))

    @property
    def notes(self) -> List[Note]:
        """Why values a reader would expect are null or qualified."""
        return self._key('notes', lambda v: [Note._from_json(x) for x in v])

    @property
    def operating_speed(self) -> Optional[Speed]:
        """The key `operating_speed` of the JSON."""
        return self._key('operating_speed', lambda v: _optional(v, lambda v: Speed._from_json(v)))

    @property
    def orthogonality_residual(self) -> Optional[Residual]:
        """The key `orthogonality_residual` of the JSON."""
        return self._key('orthogonality_residual', lambda v: _optional(v, lambda v: Residual._from_json(v)))

    @property
    def parameters(self) -> List[Parameter]:
        """The key `parameters` of the JSON."""
        return self._key('parameters', lambda v: [Parameter._from_json(x) for x in v])

    @property
    def rayleigh(self) -> Optional[Rayleigh]:
        """The key `rayleigh` of the JSON."""
        return self._key('rayleigh', lambda v: _optional(v, lambda v: Rayleigh._from_json(v)))

    @property
    def response(self) -> Optional[Response]:
        """The forced response (`[response]`, or harmonic forces in `[forces]`); null
        otherwise."""
        return self._key('response', lambda v: _optional(v, lambda v: Response._from_json(v)))

    @property
    def routes_agree(self) -> Optional[bool]:
        """Newton's law and the influence coefficients agree with Lagrange's equation (checked
        exactly), for `[elements]` input; null otherwise."""
        return self._key('routes_agree')

    @property
    def schema(self) -> str:
        """The key `schema` of the JSON."""
        return self._key('schema')

    @property
    def second_order_energies(self) -> Optional[Quadratic]:
        """For energies that are not quadratic: their second-order forms; null otherwise."""
        return self._key('second_order_energies', lambda v: _optional(v, lambda v: Quadratic._from_json(v)))

    @property
    def self_check(self) -> Optional[SelfCheck]:
        """The key `self_check` of the JSON."""
        return self._key('self_check', lambda v: _optional(v, lambda v: SelfCheck._from_json(v)))

    @property
    def sparse(self) -> Optional[Sparse]:
        """The sparse solution of a model given by Matrix Market files; null otherwise."""
        return self._key('sparse', lambda v: _optional(v, lambda v: Sparse._from_json(v)))

    @property
    def stability(self) -> Optional[Stability]:
        """Whether the equilibrium is stable, and which modes are not."""
        return self._key('stability', lambda v: _optional(v, lambda v: Stability._from_json(v)))

    @property
    def stiffness_influence(self) -> Optional[List[Influence]]:
        """The stiffness influence coefficients, one entry per column of K, for `[elements]`
        input; null otherwise."""
        return self._key('stiffness_influence', lambda v: _optional(v, lambda v: [Influence._from_json(x) for x in v]))

    @property
    def stiffness_matrix(self) -> List[List[str]]:
        """The key `stiffness_matrix` of the JSON."""
        return self._key('stiffness_matrix')

    @property
    def title(self) -> str:
        """The key `title` of the JSON."""
        return self._key('title')

    @property
    def whirling(self) -> Optional[Whirling]:
        """The key `whirling` of the JSON."""
        return self._key('whirling', lambda v: _optional(v, lambda v: Whirling._from_json(v)))


class MarkingFields(Document):
    """A student's answer file as `mdof check --format json` marks it: every part the problem
    can be asked about, with its verdict, marks and feedback; entries are 1-based as the
    student numbered them.

    Every key of the JSON is a property of the same name, typed and documented
    from the JSON Schema; ``to_dict()`` gives the JSON itself.
    """

    @property
    def marks(self) -> float:
        """The key `marks` of the JSON."""
        return self._key('marks')

    @property
    def max(self) -> float:
        """The key `max` of the JSON."""
        return self._key('max')

    @property
    def parts(self) -> List[Part]:
        """The key `parts` of the JSON."""
        return self._key('parts', lambda v: [Part._from_json(x) for x in v])

    @property
    def problem(self) -> str:
        """The key `problem` of the JSON."""
        return self._key('problem')

    @property
    def schema(self) -> str:
        """The key `schema` of the JSON."""
        return self._key('schema')

    @property
    def student(self) -> Optional[str]:
        """The key `student` of the JSON."""
        return self._key('student')
