"""MFEM's H1 pyramid of order p >= 2 (H1_FuentesPyramidElement, Fuentes et
al.): its space and its node positions, in exact arithmetic over any field
whose elements support + - * / with ints (fractions.Fraction; the Q(sqrt 5)
numbers of tools/gen_gl_tables.py).  Shared by tools/gen_tables.py (hovalid's
type 205 at equispaced nodes, MFEM's H1@U_, exact) and tools/gen_gl_tables.py
(the same element at MFEM's Gauss-Lobatto nodes, H1_, rounded with a proved
bound).  Python standard library only.

The space, in the collapsed coordinates (u, v, w) = (xi / (1 - zeta),
eta / (1 - zeta), zeta) of hovalid's corner pyramid (MFEM's reference pyramid),
measured with MFEM (PyMFEM 4.10, CalcShape at 200 random points, ranks by
SVD, p = 2, 3, 4: 15, 37, 77 dofs): Bergot's space (Gmsh's pyramids)
    u^a v^b (1 - w)^max(a,b) w^k,  a, b <= p, k <= p - max(a, b)
plus the interior bubbles
    u (1 - u) v (1 - v) w (1 - w) u^a v^b w^c,  a, b, c <= p - 2,
which overlap Bergot's space (30 + 8 functions span 37 at p = 3): basis()
keeps the first functions of that list that are independent (exactly, by
their values at the (p+1)^3 collapsed lattice points, which determine them:
all lie in Q_p of (u, v, w)).

The nodes (MFEM's H1_FuentesPyramidElement, checked against GetNodes() for
the equispaced and Gauss-Lobatto points cp[0..p] of [0, 1]): a surface lattice
point (a, b, c) (units 1/p of xi, eta, zeta) is at (cp[a], cp[b], 0) on the
base, and on a triangular face with vertices V0, V1, V2 and barycentric
lattice indices (n0, n1, n2) at sum V_i cp[n_i] / sum cp[n_i] (edges
included); interior dof (i, j, k), 1 <= i, j, k <= p - 1, i fastest, is at the
collapsed point (cp[i], cp[j], cp[k])."""


def power(x, e, one):
    r = one
    for _ in range(e):
        r = r * x
    return r


def functions(p):
    """the spanning list: ('B', a, b, k) Bergot, ('I', a, b, c) bubbles"""
    out = []
    for a in range(p + 1):
        for b in range(p + 1):
            for k in range(p - max(a, b) + 1):
                out.append(("B", a, b, k))
    for c in range(p - 1):
        for b in range(p - 1):
            for a in range(p - 1):
                out.append(("I", a, b, c))
    return out


def evaluate(f, x, one):
    """function f at collapsed x = (u, v, w)"""
    u, v, w = x
    if f[0] == "B":
        _, a, b, k = f
        return power(u, a, one) * power(v, b, one) * power(one - w, max(a, b), one) * power(w, k, one)
    _, a, b, c = f
    return (u * (one - u) * v * (one - v) * w * (one - w) *
            power(u, a, one) * power(v, b, one) * power(w, c, one))


def rank_select(rows, zero):
    """indices of a maximal independent subset of the columns of rows (a list
    of lists), greedily from the left; exact Gaussian elimination"""
    ncol = len(rows[0])
    basis = []  # reduced vectors (as columns over the rows) with their pivot
    keep = []
    for j in range(ncol):
        v = [r[j] for r in rows]
        for piv, bv in basis:
            if v[piv] != zero:
                f = v[piv] / bv[piv]
                v = [x - f * y for x, y in zip(v, bv)]
        nz = [i for i, x in enumerate(v) if x != zero]
        if nz:
            basis.append((nz[0], v))
            keep.append(j)
    return keep


def basis(p, frac):
    """a basis of the space (p^3 + 3p + 1 functions), as function tags"""
    one = frac(1)
    lat = [(frac(a, p), frac(b, p), frac(c, p)) for c in range(p + 1) for b in range(p + 1) for a in range(p + 1)]
    fs = functions(p)
    rows = [[evaluate(f, x, one) for f in fs] for x in lat]
    keep = rank_select(rows, frac(0))
    assert len(keep) == p ** 3 + 3 * p + 1, (p, len(keep))
    return [fs[j] for j in keep]


def node_collapsed(p, lat, cp, one):
    """collapsed coordinates (u, v, w) of hovalid's node with lattice entry
    lat (a surface point (a, b, c) >= 0, or an interior dof (-i, -j, -k));
    cp: the p + 1 points of [0, 1] (field elements).  The apex is (0, 0, 1)."""
    a, b, c = lat
    if a < 0:
        return (cp[-a], cp[-b], cp[-c])
    if c == p:
        return (0 * one, 0 * one, one)
    if c == 0:
        return (cp[a], cp[b], 0 * one)
    # a lateral face: xi = 0 (a == 0), eta = 0 (b == 0), xi = 1 - zeta
    # (a == p - c) or eta = 1 - zeta (b == p - c); the triangle's vertices
    # (base corners B0, B1 and the apex) and barycentric indices
    if b == 0:
        V, n = [(0, 0, 0), (1, 0, 0), (0, 0, 1)], [p - a - c, a, c]
    elif a == 0:
        V, n = [(0, 0, 0), (0, 1, 0), (0, 0, 1)], [p - b - c, b, c]
    elif a == p - c:
        V, n = [(1, 0, 0), (1, 1, 0), (0, 0, 1)], [p - b - c, b, c]
    elif b == p - c:
        V, n = [(0, 1, 0), (1, 1, 0), (0, 0, 1)], [p - a - c, a, c]
    else:
        raise ValueError("not a surface lattice point: %r" % (lat,))
    s = cp[n[0]] + cp[n[1]] + cp[n[2]]
    xi = [sum((cp[n[i]] * V[i][d] for i in range(3)), 0 * one) / s for d in range(3)]
    return (xi[0] / (one - xi[2]), xi[1] / (one - xi[2]), xi[2])


def nodal_values(p, lats, cp, pts, frac, one):
    """V[q][j]: the nodal function of node j (lattice entries lats, points cp)
    at the collapsed points pts; frac makes the space's rationals, one the
    field's 1"""
    fs = basis(p, frac)
    X = [node_collapsed(p, l, cp, one) for l in lats]
    n = len(fs)
    assert len(X) == n
    A = [[evaluate(f, x, one) for f in fs] + [one if i == j else 0 * one for j in range(n)] for i, x in enumerate(X)]
    for c in range(n):  # Gauss-Jordan: the inverse of the node Vandermonde
        piv = next(r for r in range(c, n) if A[r][c] != 0 * one)
        A[c], A[piv] = A[piv], A[c]
        iv = one / A[c][c]
        A[c] = [x * iv for x in A[c]]
        for r in range(n):
            if r != c and A[r][c] != 0 * one:
                g = A[r][c]
                A[r] = [x - g * y for x, y in zip(A[r], A[c])]
    Cinv = [row[n:] for row in A]  # Cinv[f][j]: coefficient of function f in node j's function
    out = []
    for x in pts:
        fv = [evaluate(f, x, one) for f in fs]
        out.append([sum((fv[f] * Cinv[f][j] for f in range(n)), 0 * one) for j in range(n)])
    return out


def interior(p):
    """the interior dofs' lattice entries, MFEM's order (i fastest)"""
    return [(-i, -j, -k) for k in range(1, p) for j in range(1, p) for i in range(1, p)]
