"""hovalid: certify the geometric validity of curved (high-order) finite elements.

For every element hovalid proves that the Jacobian determinant J is strictly
positive on the whole reference element (valid), or exhibits a point where
J <= 0 (invalid, with that witness point), or -- only when the per-element work
budget runs out -- says undecided with proved bounds on min J.  The answers are
those of the C library and the ``hovalid`` command-line tool (the same code,
compiled into this package).

Entry points: :func:`certify` (numpy arrays), :func:`read` / :func:`certify_file`
/ :func:`certify_mesh` (any mesh file hovalid reads), :func:`from_meshio` /
:func:`certify_meshio` (meshio meshes, VTK node order) and
:func:`certify_gmsh_model` (the mesh in the ``gmsh`` module's current model).
``python -m hovalid FILE...`` runs the command-line tool.
"""
from __future__ import annotations

import os as _os

# OpenMP threads that spin while they wait fight every other process for the
# cores (the CLI sets the same for itself); the runtime reads this when it is
# loaded, i.e. on the import below.  A value the user set is kept.
_os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

from typing import Any, Dict, Optional, Tuple, Union  # noqa: E402

import numpy as np  # noqa: E402
from numpy.typing import ArrayLike  # noqa: E402

from . import _core  # noqa: E402

__version__ = _core.VERSION
__all__ = ["certify", "certify_mesh", "certify_file", "read", "from_meshio", "certify_meshio",
           "certify_gmsh_model", "Mesh", "Results", "FormatError", "have_gmp", "have_exodus",
           "VALID", "INVALID", "UNDECIDED", "SKIPPED", "VERDICTS", "STATUSES", "cli_path"]

VALID, INVALID, UNDECIDED, SKIPPED = 0, 1, 2, 3
_VERDICTS, _STATUSES = _core.names()
VERDICTS: Tuple[str, ...] = tuple(_VERDICTS)  #: verdict names by number ("valid", ...)
STATUSES: Tuple[str, ...] = tuple(_STATUSES)  #: status names by number ("ok", "tangled", ...)
_EXACT = {"auto": 0, "always": 1, "never": 2}
_BASIS = {"lagrange": 0, "bezier": 1, "serendipity": 2}
_FORMATS = {0: "unknown", 1: "msh", 2: "vtk", 3: "vtu", 4: "mfem-nurbs", 5: "mfem", 6: "netcdf",
            7: "hdf5", 8: "gzip", 9: "zip", 10: "medit", 11: "xml", 12: "adf"}
_EIO, _EFORMAT, _ENOMEM, _EUNSUPPORTED = -4, -5, -2, -3
_Path = Union[str, bytes, "_os.PathLike[str]"]


class FormatError(ValueError):
    """A file hovalid cannot read as a mesh: malformed, truncated, hostile, or
    of a format hovalid does not read.  ``str(e)`` is the reader's message,
    ``"file:line: message"`` (or ``"file: message"`` where no line applies);
    ``e.filename``, ``e.line`` (int or None) and ``e.reason`` are its parts.
    A subclass of ValueError: the file's content is at fault, not the system
    (a file that cannot be opened raises OSError)."""

    def __init__(self, message: str, filename: Optional[str] = None):
        super().__init__(message)
        self.filename = filename
        self.line: Optional[int] = None
        self.reason = message
        if filename is not None and message.startswith(filename + ":"):
            rest = message[len(filename) + 1:]
            head, sep, tail = rest.partition(":")
            if sep and head.isdigit():
                self.line, self.reason = int(head), tail.strip()
            else:
                self.reason = rest.strip()


# ---- element types -------------------------------------------------------------------

# (gmsh_type, dim, nnodes, gmsh_name, supported, shape, order, basis, hv_name)
_TYPES = {row[0]: row for row in _core.gmsh_types()}
_SHAPES = {"triangle": 1, "tri": 1, "quad": 2, "quadrilateral": 2, "tetra": 3, "tet": 3,
           "tetrahedron": 3, "hexahedron": 4, "hex": 4, "wedge": 5, "prism": 5, "pyramid": 6, "pyr": 6}
# meshio's cell type names (meshio.gmsh's table) for the types hovalid knows
_MESHIO_GMSH = {
    "vertex": 15, "line": 1, "line3": 8, "line4": 26, "triangle": 2, "triangle6": 9,
    "triangle10": 21, "triangle15": 23, "quad": 3, "quad8": 16, "quad9": 10, "quad16": 36,
    "tetra": 4, "tetra10": 11, "tetra20": 29, "tetra35": 30, "hexahedron": 5, "hexahedron20": 17,
    "hexahedron27": 12, "hexahedron64": 92, "wedge": 6, "wedge15": 18, "wedge18": 13,
    "pyramid": 7, "pyramid13": 19, "pyramid14": 14, "triangle21": 25, "quad25": 37, "quad36": 38,
    "tetra56": 31, "hexahedron125": 93, "wedge40": 90, "wedge75": 91}
# meshio's names that are VTK cell types, and the VTK type (meshio._vtk_common)
_MESHIO_VTK = {
    "vertex": 1, "line": 3, "triangle": 5, "quad": 9, "tetra": 10, "hexahedron": 12, "wedge": 13,
    "pyramid": 14, "line3": 21, "triangle6": 22, "quad8": 23, "tetra10": 24, "hexahedron20": 25,
    "wedge15": 26, "pyramid13": 27, "quad9": 28, "hexahedron27": 29, "wedge18": 32,
    "VTK_LAGRANGE_CURVE": 68, "VTK_LAGRANGE_TRIANGLE": 69, "VTK_LAGRANGE_QUADRILATERAL": 70,
    "VTK_LAGRANGE_TETRAHEDRON": 71, "VTK_LAGRANGE_HEXAHEDRON": 72, "VTK_LAGRANGE_WEDGE": 73,
    "VTK_LAGRANGE_PYRAMID": 74, "VTK_BEZIER_CURVE": 75, "VTK_BEZIER_TRIANGLE": 76,
    "VTK_BEZIER_QUADRILATERAL": 77, "VTK_BEZIER_TETRAHEDRON": 78, "VTK_BEZIER_HEXAHEDRON": 79,
    "VTK_BEZIER_WEDGE": 80, "VTK_BEZIER_PYRAMID": 81}
_VTK_LOWER = {1: 15, 3: 1, 21: 8, 68: 8, 75: 8}  # points and curves: kept (Gmsh type), skipped


def _names() -> Dict[str, int]:
    d: Dict[str, int] = {}
    for g, (_, _, nn, gname, sup, _, _, _, hname) in _TYPES.items():
        d[gname.lower().replace(" ", "")] = g
        if sup and hname not in d:
            d[hname] = g
    for k, g in _MESHIO_GMSH.items():
        d.setdefault(k, g)
    return d


_NAME_TO_GMSH = _names()
# the VTK node order of each Gmsh type hovalid's VTK reader knows (hv_vtk_cell_type): the
# Lagrange cells and the classic quadratic ones agree for every type, so one per Gmsh type
_VTK_PERM: Dict[int, np.ndarray] = {}
for _vt in list(range(1, 82)):
    for _g, _row in _TYPES.items():
        _r = _core.vtk_cell_type(_vt, _row[2]) if _row[2] > 0 else None
        if _r and _r[0] == _g and _g not in _VTK_PERM:
            _VTK_PERM[_g] = np.array(_r[2], dtype=np.intp)


def _type_number(cell_type: Union[int, str], order: Optional[int]) -> int:
    """A Gmsh type number from a number, a name ("tetra10", "tet10", "Tetrahedron 10") or a
    shape name with order ("tetra", order=2)."""
    if isinstance(cell_type, (int, np.integer)) and not isinstance(cell_type, bool):
        g = int(cell_type)
        if g not in _TYPES:
            raise ValueError(f"cell_type {g}: not a Gmsh element type hovalid knows")
    elif isinstance(cell_type, str):
        key = cell_type.strip().lower().replace(" ", "")
        if key in _SHAPES:  # a shape: linear unless order says (meshio's "triangle" is linear)
            shape, order = _SHAPES[key], 1 if order is None else order
            hits = [g for g, r in _TYPES.items() if r[4] and r[5] == shape and r[6] == order and r[7] == 0]
            if not hits:
                raise ValueError(f"cell_type {cell_type!r} of order {order}: not supported by hovalid")
            return hits[0]
        if key not in _NAME_TO_GMSH:
            raise ValueError(f"cell_type {cell_type!r}: unknown (a Gmsh type number, or a name like "
                             "'tetra10', 'tet10', 'triangle6', 'hexahedron27')")
        g = _NAME_TO_GMSH[key]
    else:
        raise TypeError("cell_type: a Gmsh type number or a name like 'tetra10'")
    if order is not None and _TYPES[g][4] and _TYPES[g][6] != order:
        raise ValueError(f"cell_type {cell_type!r} has order {_TYPES[g][6]}, not {order}")
    return g


def _type_names(gmsh_type: np.ndarray) -> np.ndarray:
    """hovalid's short names ('tet10'), '?' for types it does not certify."""
    out = np.full(len(gmsh_type), "?", dtype=object)
    for g in np.unique(gmsh_type):
        r = _TYPES.get(int(g))
        if r is not None and r[4]:
            out[gmsh_type == g] = r[8]
    return out


# ---- results -------------------------------------------------------------------------

class Results:
    """The result of certifying a mesh: one entry per element, numpy arrays.

    Attributes
    ----------
    verdict : int32 array
        0 valid (J > 0 proved on the whole element), 1 invalid (a point with
        J <= 0 exists: ``witness_ref``), 2 undecided (the budget ran out, or
        only exact arithmetic could decide; the bounds still hold), 3 skipped
        (lower-dimensional or unsupported element; nothing is claimed).
        Names in :data:`VERDICTS`.
    status : int32 array
        Why (names in :data:`STATUSES`): ok; tangled, reversed (J < 0
        everywhere), collapsed (J = 0 identically), degenerate; budget, depth,
        inexact, nonfinite, badweight; unsupported.
    jmin_lower, jmin_upper : float64 arrays
        Proved bounds: ``jmin_lower <= min J <= jmin_upper`` (-inf / +inf
        when nothing is proved).  J is d x / d xi on hovalid's reference
        elements (unit simplex, [0,1]^n boxes); for rational elements, NURBS
        spans and surfaces the bounds are those of a sign polynomial (its sign
        is J's, its size has no meaning).
    witness_ref, witness_xyz : (n, 3) float64 arrays
        For invalid elements: the reference point (exact) where J <= 0 and
        the physical point there (rounded); zeros otherwise.
    subdomains : int32 array
        Sub-domains examined.
    exact : bool array
        True where exact (GMP) arithmetic was used.
    element : array
        The element ids: the file's tags (0-based MFEM numbers, 1-based VTK
        positions), Gmsh's element tags, or for :func:`certify` 0..n-1; for
        MFEM NURBS meshes strings "patch:p:i:j[:k]" as in the CLI's CSV.
    gmsh_type : int32 array
        Each element's Gmsh type (-1 for NURBS spans).
    """

    def __init__(self, n: int, element: np.ndarray, gmsh_type: np.ndarray, dim: int, planar: bool,
                 kinds: Optional[np.ndarray] = None):
        self.verdict = np.empty(n, np.int32)
        self.status = np.empty(n, np.int32)
        self.jmin_lower = np.empty(n, np.float64)
        self.jmin_upper = np.empty(n, np.float64)
        self.witness_ref = np.empty((n, 3), np.float64)
        self.witness_xyz = np.empty((n, 3), np.float64)
        self.subdomains = np.empty(n, np.int32)
        self.exact = np.empty(n, np.bool_)
        self.element = element
        self.gmsh_type = gmsh_type
        self.dim = dim
        self.planar = bool(planar)
        self._kinds = kinds

    def _outputs(self) -> tuple:
        return (self.verdict, self.status, self.jmin_lower, self.jmin_upper, self.witness_ref,
                self.witness_xyz, self.subdomains, self.exact.view(np.uint8))

    def __len__(self) -> int:
        return len(self.verdict)

    @property
    def type_name(self) -> np.ndarray:
        """hovalid's type name per element ('tet10', 'nurbs2x2'; '?' when not certified)."""
        return self._kinds if self._kinds is not None else _type_names(self.gmsh_type)

    @property
    def verdict_name(self) -> np.ndarray:
        return np.array(VERDICTS, dtype=object)[self.verdict]

    @property
    def status_name(self) -> np.ndarray:
        return np.array(STATUSES, dtype=object)[self.status]

    @property
    def all_valid(self) -> bool:
        """True when every certified element is valid (skipped ones do not count)."""
        return bool(np.all((self.verdict == VALID) | (self.verdict == SKIPPED)))

    def exit_status(self) -> int:
        """The CLI's exit status: 0 all valid, 1 some invalid, 2 some undecided and none invalid."""
        if np.any(self.verdict == INVALID):
            return 1
        return 2 if np.any(self.verdict == UNDECIDED) else 0

    def summary(self) -> Dict[str, Any]:
        """The counts of the CLI's ``--json`` summary (no timings, no skipped-type detail)."""
        v, st = self.verdict, self.status
        cert = v != SKIPPED
        n = [int(np.count_nonzero(v == k)) for k in range(4)]
        s = np.bincount(st[cert], minlength=len(STATUSES))
        out: Dict[str, Any] = {
            "elements": len(v), "certified": int(np.count_nonzero(cert)),
            "valid": n[0], "invalid": n[1], "undecided": n[2], "skipped": n[3],
            "reversed": int(s[2]), "tangled": int(s[1]), "collapsed": int(s[3]), "degenerate": int(s[9]),
            "undecided_budget": int(s[4]), "undecided_depth": int(s[10]), "undecided_inexact": int(s[5]),
            "nonfinite": int(s[6]),
            "subdivided": int(np.count_nonzero(self.subdomains[cert] > 1)),
            "exact": int(np.count_nonzero(self.exact[cert])),
            "surface_elements": int(np.count_nonzero(cert)) if self.dim == 2 and not self.planar else 0,
        }
        if out["certified"]:
            lo, hi = float(self.jmin_lower[cert].min()), float(self.jmin_upper[cert].min())
            out["jmin_lower"] = None if np.isinf(lo) else lo
            out["jmin_upper"] = None if np.isinf(hi) else hi
        types: Dict[str, Dict[str, int]] = {}
        names = self.type_name
        if self._kinds is None:
            for g in sorted(set(int(x) for x in np.unique(self.gmsh_type[cert]))):
                m = cert & (self.gmsh_type == g)
                types[_TYPES[g][8]] = {"gmsh_type": g, **{VERDICTS[k]: int(np.count_nonzero(v[m] == k))
                                                          for k in range(3)}}
        else:
            for k in dict.fromkeys(names[cert]):
                m = cert & (names == k)
                types[k] = {VERDICTS[j]: int(np.count_nonzero(v[m] == j)) for j in range(3)}
        out["types"] = types
        return out

    def __repr__(self) -> str:
        s = self.summary()
        return (f"<hovalid.Results: {s['elements']} elements, {s['valid']} valid, {s['invalid']} invalid, "
                f"{s['undecided']} undecided, {s['skipped']} skipped>")


# ---- meshes --------------------------------------------------------------------------

class Mesh:
    """A mesh: nodes and elements of any Gmsh type, in Gmsh node order.

    Attributes
    ----------
    points : (nnodes, 3) float64 array
    gmsh_type : (nelem,) int32 array
        Gmsh type per element (negative or unknown types: kept and skipped).
    tag : (nelem,) int64 array
        Element ids (the file's).
    conn_ptr : (nelem + 1,) int64 array
        Offsets into ``conn``: element e has nodes ``conn[conn_ptr[e]:conn_ptr[e+1]]``.
    conn : int64 array
        0-based node indices.
    basis : None or (nelem,) int32 array
        None (all Lagrange, or serendipity by type) or per element 0 Lagrange,
        1 Bezier, 2 serendipity, 3 other nodes (skipped).
    weights : None or (nnodes,) float64 array
        Rational weights of Bezier elements.
    dim : int
        The largest element dimension.
    planar : bool
        True when dim == 2 and every node has the same z (else 2D elements
        are certified as surfaces: n . n0 > 0).
    format : str
        "msh", "vtu", "vtk", "mfem", "mfem-nurbs", "hdf5" (CGNS), "netcdf"
        (Exodus), "adf" (CGNS), or "arrays".
    patches : list of dict, for MFEM NURBS meshes (then the element arrays are empty)
    """

    def __init__(self, points: ArrayLike, gmsh_type: ArrayLike, tag: ArrayLike, conn_ptr: ArrayLike,
                 conn: ArrayLike, basis: Optional[ArrayLike] = None, weights: Optional[ArrayLike] = None,
                 dim: Optional[int] = None, planar: Optional[bool] = None, format: str = "arrays",
                 path: Optional[str] = None):
        p = np.asarray(points, dtype=np.float64)
        if p.ndim == 2 and p.shape[1] == 2:
            p = np.concatenate([p, np.zeros((len(p), 1))], axis=1)
        if p.ndim != 2 or p.shape[1] != 3:
            raise ValueError(f"points: shape (n, 2) or (n, 3) needed, not {p.shape}")
        self.points = np.ascontiguousarray(p)
        self.gmsh_type = np.ascontiguousarray(gmsh_type, dtype=np.int32)
        self.tag = np.ascontiguousarray(tag, dtype=np.int64)
        self.conn_ptr = np.ascontiguousarray(conn_ptr, dtype=np.int64)
        self.conn = np.ascontiguousarray(conn, dtype=np.int64)
        self.basis = None if basis is None else np.ascontiguousarray(basis, dtype=np.int32)
        self.weights = None if weights is None else np.ascontiguousarray(weights, dtype=np.float64)
        if dim is None:
            dims = [_TYPES[int(g)][1] for g in np.unique(self.gmsh_type) if int(g) in _TYPES]
            dim = max(dims, default=0)
        self.dim = int(dim)
        if planar is None:
            z = self.points[:, 2]
            planar = self.dim == 2 and (len(z) == 0 or bool(np.all(z == z[0])))
        self.planar = bool(planar)
        self.format = format
        self.path = path
        self.patches: list = []
        self._nurbs = None

    @property
    def nelem(self) -> int:
        return len(self.gmsh_type)

    def cells(self) -> Dict[int, Tuple[np.ndarray, np.ndarray]]:
        """Elements by Gmsh type: {gmsh_type: (tags, (n, nodes) connectivity)}."""
        out = {}
        counts = np.diff(self.conn_ptr)
        for g in np.unique(self.gmsh_type):
            idx = np.flatnonzero(self.gmsh_type == g)
            k = counts[idx]
            if len(k) and np.all(k == k[0]):
                rows = self.conn_ptr[idx][:, None] + np.arange(k[0])[None, :]
                out[int(g)] = (self.tag[idx], self.conn[rows])
        return out

    def __repr__(self) -> str:
        if self._nurbs is not None:
            return f"<hovalid.Mesh: MFEM NURBS, {len(self.patches)} patches, dim {self.dim}>"
        return f"<hovalid.Mesh: {len(self.points)} nodes, {self.nelem} elements, dim {self.dim}>"


def _check_points(points, what="points") -> np.ndarray:
    p = np.asarray(points)
    if p.dtype == np.bool_ or not (np.issubdtype(p.dtype, np.floating) or np.issubdtype(p.dtype, np.integer)):
        raise ValueError(f"{what}: real numbers needed, not dtype {p.dtype}")
    if p.ndim != 2 or p.shape[1] not in (2, 3):
        raise ValueError(f"{what}: shape (n, 2) or (n, 3) needed, not {p.shape}")
    p = p.astype(np.float64)
    if p.shape[1] == 2:
        p = np.concatenate([p, np.zeros((len(p), 1))], axis=1)
    return np.ascontiguousarray(p)


def _check_cells(cells, nnodes: int, npts: int, label: str) -> np.ndarray:
    c = np.asarray(cells)
    if not np.issubdtype(c.dtype, np.integer) or c.dtype == np.bool_:
        raise ValueError(f"{label}: integer node indices needed, not dtype {c.dtype}")
    if c.ndim != 2:
        raise ValueError(f"{label}: shape (n, nodes per cell) needed, not {c.shape}")
    if c.shape[1] != npts:
        raise ValueError(f"{label}: element 0 has {c.shape[1]} nodes, its type needs {npts}")
    if c.size:
        bad = (c < 0) | (c >= nnodes)
        if bad.any():
            e = int(np.flatnonzero(bad.any(axis=1))[0])
            k = int(c[e][bad[e]][0])
            raise ValueError(f"{label}: element {e}: node index {k} out of range 0..{nnodes - 1}")
    return c.astype(np.int64, copy=False)  # int64 arrays are used as they are (not written to)


def _check_finite(points: np.ndarray, cells: np.ndarray, label: str, first: int = 0) -> None:
    bad_node = ~np.isfinite(points).all(axis=1)
    if bad_node.any() and cells.size:
        used = bad_node[cells].any(axis=1)
        if used.any():
            e = int(np.flatnonzero(used)[0])
            k = int(cells[e][bad_node[cells[e]]][0])
            raise ValueError(f"{label}: element {e + first}: node {k} has a coordinate that is NaN or infinite")


def _build(points: np.ndarray, blocks, weights=None, tags=None) -> Mesh:
    """A Mesh from (gmsh_type, (n, k) int64 connectivity in Gmsh order, basis or None) blocks."""
    if blocks:
        gt = np.concatenate([np.full(len(c), g, np.int32) for g, c, _ in blocks])
        conn = np.concatenate([c.reshape(-1) for _, c, _ in blocks]) if len(blocks) > 1 \
            else np.ascontiguousarray(blocks[0][1]).reshape(-1)  # one block: no copy
        counts = np.concatenate([np.full(len(c), c.shape[1], np.int64) for _, c, _ in blocks])
    else:
        gt, conn, counts = np.zeros(0, np.int32), np.zeros(0, np.int64), np.zeros(0, np.int64)
    ptr = np.zeros(len(gt) + 1, np.int64)
    np.cumsum(counts, out=ptr[1:])
    basis = None
    if any(b for _, _, b in blocks):
        basis = np.concatenate([np.full(len(c), b or 0, np.int32) for _, c, b in blocks])
    if tags is None:
        tags = np.arange(len(gt), dtype=np.int64)
    return Mesh(points, gt, tags, ptr, conn, basis=basis, weights=weights)


def _opts(exact, budget, max_depth, classify, threads):
    if isinstance(exact, bool):
        exact = "always" if exact else "never"
    if exact not in _EXACT:
        raise ValueError(f"exact must be 'auto', 'always' or 'never', not {exact!r}")
    if exact == "always" and not have_gmp():
        raise ValueError("exact='always': this build has no GMP")
    if int(budget) < 1:
        raise ValueError(f"budget must be >= 1, not {budget}")
    if not 0 <= int(max_depth) <= 1000:
        raise ValueError(f"max_depth must be 0..1000, not {max_depth}")
    if int(threads) < 0:
        raise ValueError(f"threads must be >= 0 (0: OpenMP's default), not {threads}")
    return int(budget), int(max_depth), _EXACT[exact], 1 if classify else 0, int(threads)


def certify_mesh(mesh: Mesh, *, threads: int = 0, exact: Union[str, bool] = "auto", budget: int = 4096,
                 max_depth: int = 50, classify: bool = True) -> Results:
    """Certify every element of a :class:`Mesh` (as the CLI does: elements of a
    lower dimension than the mesh and unsupported types are skipped; 2D
    elements off a z = const plane are certified as surfaces).  Options as
    :func:`certify`.  Returns :class:`Results` in the mesh's element order
    (for MFEM NURBS meshes: every span of every patch, as the CLI's CSV)."""
    o = _opts(exact, budget, max_depth, classify, threads)
    if mesh._nurbs is not None:
        n = sum(p["spans_total"] for p in mesh.patches)
        ids, kinds = [], []
        for i, p in enumerate(mesh.patches, 1):
            ns, d = p["spans"], p["dim"]
            kind = ("nurbs" if p["rational"] else "bspline") + "x".join(str(x) for x in p["degree"][:d])
            for s in range(p["spans_total"]):
                a, b, c = s % ns[0], s // ns[0] % ns[1], s // (ns[0] * ns[1])
                ids.append(f"patch:{i}:{a}:{b}" if d == 2 else f"patch:{i}:{a}:{b}:{c}")
                kinds.append(kind)
        r = Results(n, np.array(ids, dtype=object), np.full(n, -1, np.int32), mesh.dim, True,
                    kinds=np.array(kinds, dtype=object))
        _core.certify_nurbs(mesh._nurbs, *o, r._outputs())
        return r
    counts = np.diff(mesh.conn_ptr)
    for g in np.unique(mesh.gmsh_type):
        row = _TYPES.get(int(g))
        if row is None:
            continue
        idx = np.flatnonzero((mesh.gmsh_type == g) & (counts != row[2]))
        if len(idx):
            e = int(idx[0])
            raise ValueError(f"element {e} (tag {int(mesh.tag[e])}): {row[3]} needs {row[2]} nodes, has {int(counts[e])}")
    r = Results(mesh.nelem, mesh.tag, mesh.gmsh_type, mesh.dim, mesh.planar)
    _core.certify(mesh.points, mesh.dim, int(mesh.planar), mesh.gmsh_type, mesh.conn_ptr, mesh.conn,
                  mesh.basis, mesh.weights, *o, r._outputs())
    return r


def certify(points: ArrayLike, cells: ArrayLike, cell_type: Union[int, str], *, basis: str = "lagrange",
            weights: Optional[ArrayLike] = None,
            order: Optional[int] = None, node_order: str = "gmsh", threads: int = 0,
            exact: Union[str, bool] = "auto", budget: int = 4096, max_depth: int = 50,
            classify: bool = True) -> Results:
    """Certify elements of one type given as numpy arrays.

    Parameters
    ----------
    points : (nnodes, 2) or (nnodes, 3) array of real numbers
        Node coordinates.  2D elements whose nodes do not all have the same z
        are certified as surfaces (the normal n = x_xi x x_eta never vanishes
        and stays within 90 degrees of the straight element's normal).
    cells : (n, nodes_per_cell) integer array
        0-based node indices of each element.
    cell_type : int or str
        A Gmsh type number (11: 10-node tetrahedron) or a name: meshio's
        ("tetra10", "hexahedron27"), hovalid's ("tet10", "hex27") or Gmsh's
        ("Tetrahedron 10"); or a shape ("tetra", "triangle", "quad",
        "hexahedron", "wedge", "pyramid") with ``order`` (default 1).
    basis : "lagrange" | "bezier" | "serendipity"
        What the nodes are: equispaced Lagrange nodes (the type's own nodes;
        serendipity for the types quad8, hex20, prism15, pyr13), or Bezier
        control points (not for pyramids and serendipity types).
    weights : None or (nnodes,) array
        Rational weights (basis="bezier" only).  A weight <= 0 gives undecided
        with status "badweight".
    order : int, optional
        The polynomial order, with a shape name as ``cell_type``.
    node_order : "gmsh" | "vtk"
        The order of the nodes in each row of ``cells``: Gmsh's, or VTK's
        (VTK's Lagrange and quadratic cells, as meshio and pyvista hold them).
    threads : int
        OpenMP threads (0: OpenMP's default).  Results do not depend on it.
    exact : "auto" | "always" | "never"
        auto: exact (GMP) arithmetic only where the double-precision filter
        cannot decide; never: double only (undecided, status "inexact", where
        only exact arithmetic could decide -- never a guess).
    budget : int
        Sub-domains examined per element before undecided (status "budget").
    max_depth : int
        Pieces 2^-max_depth the size of the element are not split (status "depth").
    classify : bool
        Tell reversed (J < 0 everywhere) from tangled invalid elements.

    Returns
    -------
    Results
        Per element: ``verdict`` 0 valid (J > 0 proved on the whole reference
        element), 1 invalid (``witness_ref`` is an exact reference point with
        J <= 0, ``witness_xyz`` the physical point), 2 undecided (only when the
        budget or depth ran out, or exact arithmetic was needed and not
        allowed); ``jmin_lower <= min J <= jmin_upper`` are proved bounds for
        every verdict (-inf / +inf when nothing is proved); J is d x / d xi on
        hovalid's reference elements (unit simplex, [0,1]^n boxes, unit
        triangle x [0,1] prisms; Gmsh's [-1,1] boxes give J / 2^n).

    Raises
    ------
    ValueError
        Bad arrays: wrong shape or dtype, a node index out of range, a node
        with a NaN or infinite coordinate used by an element (the message
        names the element), an unknown or unsupported type.
    """
    g = _type_number(cell_type, order)
    row = _TYPES[g]
    if not row[4]:
        raise ValueError(f"cell_type {cell_type!r} ({row[3]}): not supported by hovalid")
    if basis not in _BASIS:
        raise ValueError(f"basis must be 'lagrange', 'bezier' or 'serendipity', not {basis!r}")
    b = _BASIS[basis]
    if b == 2 and row[7] != 2:
        raise ValueError(f"basis='serendipity': {row[3]} is not a serendipity type (quad8, hex20, prism15, pyr13)")
    if b == 1 and (row[7] == 2 or row[5] == 6):
        raise ValueError(f"basis='bezier': not for {row[3]} (Bezier pyramids and serendipity types are not supported)")
    if b == 2:
        b = 0  # the type's own basis
    p = _check_points(points)
    c = _check_cells(cells, len(p), row[2], "cells")
    if row[1] == 3 and np.asarray(points).shape[1] == 2:
        raise ValueError(f"points: a 3D element type ({row[3]}) needs (n, 3) points")
    if node_order == "vtk":
        perm = _VTK_PERM.get(g)
        if perm is None:
            raise ValueError(f"node_order='vtk': hovalid knows no VTK cell for {row[3]}")
        cg = np.empty_like(c)
        cg[:, perm] = c
        c = cg
    elif node_order != "gmsh":
        raise ValueError(f"node_order must be 'gmsh' or 'vtk', not {node_order!r}")
    _check_finite(p, c, "cells")
    w = None
    if weights is not None:
        if b != 1:
            raise ValueError("weights: rational elements need basis='bezier'")
        w = np.asarray(weights)
        if not np.issubdtype(w.dtype, np.number) or np.iscomplexobj(w):
            raise ValueError(f"weights: real numbers needed, not dtype {w.dtype}")
        w = np.ascontiguousarray(w, dtype=np.float64)
        if w.shape != (len(p),):
            raise ValueError(f"weights: shape ({len(p)},) needed (one per point), not {w.shape}")
    m = _build(p, [(g, c, b)], weights=w)
    return certify_mesh(m, threads=threads, exact=exact, budget=budget, max_depth=max_depth, classify=classify)


def read(path: _Path) -> Mesh:
    """Read any mesh file hovalid reads, chosen by its content: Gmsh .msh (2.2,
    4.1), VTK (.vtu, legacy .vtk), MFEM meshes and MFEM NURBS meshes, CGNS and
    Exodus II (when built with them).  Nodes are put in Gmsh order.

    Raises FormatError ("file:line: message") for a malformed file or one of
    a format hovalid does not read, OSError when it cannot be read, MemoryError."""
    spath = _os.fsdecode(_os.fspath(path))
    r = _core.read(path)
    if r[0]:
        rc, msg = r[0], r[2]
        if rc == _ENOMEM:
            raise MemoryError(msg)
        if rc == _EIO:
            raise OSError(msg)
        raise FormatError(msg, spath)
    fmt = _FORMATS.get(r[1], str(r[1]))
    if r[2] == "nurbs":
        m = Mesh(np.zeros((0, 3)), np.zeros(0, np.int32), np.zeros(0, np.int64), np.zeros(1, np.int64),
                 np.zeros(0, np.int64), format=fmt, path=spath)
        m._nurbs = r[3]
        m.patches = [{"dim": d, "degree": deg, "spans": ns, "spans_total": tot, "rational": bool(rat),
                      "homogeneous": bool(hom)} for d, deg, ns, tot, rat, hom in _core.nurbs_info(r[3])]
        m.dim = max((p["dim"] for p in m.patches), default=0)
        return m
    dim, planar, xyz, gt, tag, ptr, conn, basis, weights = r[3:]

    def arr(b, t):
        return np.frombuffer(b, dtype=t)

    return Mesh(arr(xyz, np.float64).reshape(-1, 3), arr(gt, np.int32), arr(tag, np.int64), arr(ptr, np.int64),
                arr(conn, np.int64), basis=None if basis is None else arr(basis, np.int32),
                weights=None if weights is None else arr(weights, np.float64), dim=dim, planar=bool(planar),
                format=fmt, path=spath)


def certify_file(path: _Path, **options: Any) -> Results:
    """:func:`read` then :func:`certify_mesh` (options as :func:`certify`): the CLI's results."""
    return certify_mesh(read(path), **options)


def from_meshio(mesh: Any, *, node_order: str = "vtk", weights: Optional[ArrayLike] = None) -> Mesh:
    """A :class:`Mesh` from a ``meshio.Mesh``.

    meshio holds cells in VTK node order (its "tetra10", "hexahedron27" are
    VTK's quadratic cells, not Gmsh's): ``node_order="vtk"`` reorders them
    with the permutations of hovalid's VTK reader.  meshio's types that have
    no VTK cell of their own ("triangle10", "tetra20", "quad16", ...) are in
    Gmsh's order in meshio (its Gmsh reader and writer keep them so) and are
    taken as they are; so is meshio's linear "wedge", which meshio keeps in
    Gmsh's order (it swaps points 1-2 and 4-5 of VTK_WEDGE cells when it reads
    or writes a .vtu; hovalid's own VTK reader reads them one to one, as VTK
    defines them, so a .vtu of wedges read through meshio comes mirrored).
    ``node_order="gmsh"`` takes every block as Gmsh-ordered.
    Lines and vertices are kept and skipped (as in a file); unknown types are
    kept and skipped.  Bezier blocks ("VTK_BEZIER_*") get basis Bezier; their
    weights: ``weights``, else a point_data array "RationalWeights".
    Element ids are 1-based positions, as hovalid's VTK reader gives them."""
    p = _check_points(np.asarray(mesh.points)[:, :3] if np.ndim(mesh.points) == 2 else mesh.points)
    blocks = []
    first = 0
    any_bezier = False
    for bi, cb in enumerate(mesh.cells):
        name, data = cb.type, np.asarray(cb.data)
        label = f"cell block {bi} ({name})"
        if data.ndim != 2:
            raise ValueError(f"{label}: shape (n, nodes per cell) needed, not {data.shape}")
        npts = data.shape[1]
        vt = _MESHIO_VTK.get(name)
        g, b, perm = None, 0, None
        want = _TYPES.get(_MESHIO_GMSH.get(name, 0))
        if want is not None and want[2] != npts:
            raise ValueError(f"{label}: element {first}: {npts} nodes, {want[3]} needs {want[2]}")
        if name == "wedge":
            g = 6  # meshio keeps its linear wedge in Gmsh's order (it reorders VTK_WEDGE on .vtu I/O)
        elif node_order == "vtk" and vt is not None:
            r = _core.vtk_cell_type(vt, npts)
            if r is not None:
                g, b, perm = r[0], r[1], np.array(r[2], dtype=np.intp)
            elif vt in _VTK_LOWER:
                g = _VTK_LOWER[vt] if vt not in (68, 75) else (_NAME_TO_GMSH.get(f"line{npts}") or -vt)
            else:
                g = -vt
        elif node_order not in ("vtk", "gmsh"):
            raise ValueError(f"node_order must be 'vtk' or 'gmsh', not {node_order!r}")
        if g is None:
            g = _MESHIO_GMSH.get(name, -(vt or 0) or -1)
        row = _TYPES.get(g)
        if row is not None and row[2] != npts:
            raise ValueError(f"{label}: element {first}: {npts} nodes, {row[3]} needs {row[2]}")
        c = _check_cells(data, len(p), npts, label)
        if perm is not None:
            cg = np.empty_like(c)
            cg[:, perm] = c
            c = cg
        if row is not None and row[4] and row[1] >= 2:
            _check_finite(p, c, label, first)
        any_bezier |= b == 1
        blocks.append((g, c, b))
        first += len(c)
    w = None
    if weights is not None:
        w = weights
    elif any_bezier and "RationalWeights" in getattr(mesh, "point_data", {}):
        w = mesh.point_data["RationalWeights"]
    if w is not None:
        w = np.ascontiguousarray(w, dtype=np.float64).reshape(-1)
        if w.shape != (len(p),):
            raise ValueError(f"weights: shape ({len(p)},) needed, not {w.shape}")
    return _build(p, blocks, weights=w, tags=np.arange(1, first + 1, dtype=np.int64))


def certify_meshio(mesh: Any, *, node_order: str = "vtk", weights: Optional[ArrayLike] = None,
                   **options: Any) -> Results:
    """:func:`from_meshio` then :func:`certify_mesh` (options as :func:`certify`)."""
    return certify_mesh(from_meshio(mesh, node_order=node_order, weights=weights), **options)


def certify_gmsh_model(dim: int = -1, **options: Any) -> Results:
    """Certify the mesh of the ``gmsh`` module's current model, from its arrays
    (getNodes, getElements: Gmsh's node order), without a file.

    dim : -1 for every element (those of a lower dimension than the mesh are
    skipped, as for the .msh file the model would write), or 2 or 3 for the
    elements of that dimension only.  ``Results.element`` holds Gmsh's element
    tags, by element type in the order Gmsh gives them.  Options as
    :func:`certify`.  Needs ``import gmsh`` with a model loaded or meshed."""
    try:
        import gmsh  # noqa: F401
    except ImportError as e:  # pragma: no cover
        raise ImportError("certify_gmsh_model needs the gmsh package (pip install gmsh)") from e
    ntags, coord, _ = gmsh.model.mesh.getNodes(-1, -1, False, False)
    ntags = np.asarray(ntags, dtype=np.int64)
    pts = np.asarray(coord, dtype=np.float64).reshape(-1, 3)
    order = np.argsort(ntags, kind="stable")
    sorted_tags = ntags[order]
    blocks, tags = [], []
    # getElements, not getElementsByType: Gmsh 4.15's getElementsByType corrupts its heap on
    # the pyramids of tests/data/families-3d.msh (glibc aborts)
    types, all_tags, all_nodes = gmsh.model.mesh.getElements(dim, -1)
    first = 0
    for t, etags, enodes in zip(types, all_tags, all_nodes):
        etags = np.asarray(etags, dtype=np.int64)
        enodes = np.asarray(enodes, dtype=np.int64)
        if len(etags) == 0:
            continue
        npc = len(enodes) // len(etags)
        pos = np.searchsorted(sorted_tags, enodes)
        pos = np.minimum(pos, len(sorted_tags) - 1)
        miss = sorted_tags[pos] != enodes
        if miss.any():
            k = int(np.flatnonzero(miss)[0])
            raise ValueError(f"gmsh element {int(etags[k // npc])}: node tag {int(enodes[k])} not in the model")
        c = order[pos].reshape(-1, npc).astype(np.int64)
        row = _TYPES.get(int(t))
        if row is not None and row[4] and row[1] >= 2:
            _check_finite(pts, c, f"gmsh element type {int(t)}", first)
        blocks.append((int(t), c, 0))
        tags.append(etags)
        first += len(etags)
    m = _build(pts, blocks, tags=np.concatenate(tags) if tags else np.zeros(0, np.int64))
    return certify_mesh(m, **options)


def have_gmp() -> bool:
    """True when this build has exact (GMP) arithmetic (the package's build requires it)."""
    return bool(_core.have_gmp())


def have_exodus() -> bool:
    """True when this build reads Exodus II files."""
    return bool(_core.have_exodus())


def cli_path() -> str:
    """The path of the command-line tool shipped in this package."""
    return _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), "bin", "hovalid")
