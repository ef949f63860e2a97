"""hovalid's Python package against its own command-line tool (the one shipped in
the package, built from the same sources): every file of tests/data gives the
CLI's CSV rows; meshio meshes in VTK order; the gmsh module's model; bad arrays
and bad files; threads."""
import glob
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import hovalid

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DATA = os.path.join(ROOT, "tests", "data")
SKIP_EXT = (".txt", ".expected", ".md")


def data_files():
    out = []
    for f in sorted(glob.glob(os.path.join(DATA, "**", "*"), recursive=True)):
        rel = os.path.relpath(f, DATA)
        if os.path.isfile(f) and not rel.startswith("bad" + os.sep) and not f.endswith(SKIP_EXT):
            out.append(rel)
    return out


FILES = data_files()


def run_cli(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "hovalid", *args], cwd=cwd, capture_output=True, text=True)


def parse_csv(path):
    with open(path) as f:
        lines = f.read().splitlines()
    assert lines[0] == "element,type,verdict,jmin_lower,jmin_upper,witness,status,subdomains,exact"
    return [line.split(",") for line in lines[1:]]


def rows_of(r):
    """The CSV rows (as fields) the CLI would write for Results r."""
    rows = []
    names = r.type_name
    for e in np.flatnonzero(r.verdict != hovalid.SKIPPED):
        rows.append((str(r.element[e]), names[e], hovalid.VERDICTS[r.verdict[e]], float(r.jmin_lower[e]),
                     float(r.jmin_upper[e]),
                     (tuple(r.witness_ref[e]), tuple(r.witness_xyz[e])) if r.verdict[e] == hovalid.INVALID else None,
                     hovalid.STATUSES[r.status[e]], int(r.subdomains[e]), int(r.exact[e])))
    return rows


def csv_rows(rows):
    out = []
    for el, ty, v, lo, hi, w, st, sub, ex in rows:
        wit = None
        if w:
            a, b = w.split(":")
            wit = (tuple(float(x) for x in a.split()), tuple(float(x) for x in b.split()))
        out.append((el, ty, v, float(lo), float(hi), wit, st, int(sub), int(ex)))
    return out


def same_results(a, b):
    for k in ("verdict", "status", "jmin_lower", "jmin_upper", "witness_ref", "witness_xyz", "subdomains", "exact"):
        x, y = getattr(a, k), getattr(b, k)
        assert x.shape == y.shape, k
        assert np.array_equal(x, y, equal_nan=True), k


# the real meshes other tools wrote (read-only, beside the checkout; skipped when absent)
REAL = os.path.join(ROOT, "..", "shared", "data", "real")
REAL_FILES = sorted(os.path.join("..", "shared", "data", "real", f) for f in os.listdir(REAL)) \
    if os.path.isdir(REAL) else []


@pytest.mark.parametrize("rel", REAL_FILES)
def test_real_same_as_cli_csv(rel, tmp_path):
    test_same_as_cli_csv(rel, tmp_path, path=rel)


@pytest.mark.parametrize("rel", FILES)
def test_same_as_cli_csv(rel, tmp_path, path=None):
    """certify_file gives the CLI's --elements rows, bit for bit (the CSV has the shortest
    round-trip digits), and the CLI's --json counts; a file the CLI refuses raises
    FormatError with its message."""
    path = path or os.path.join("tests", "data", rel)
    csv = tmp_path / "out.csv"
    p = run_cli("--json", f"--elements={csv}", path)
    if p.returncode == 3:
        with pytest.raises((hovalid.FormatError, OSError, ValueError)) as e:
            old = os.getcwd()
            os.chdir(ROOT)
            try:
                hovalid.certify_file(path)
            finally:
                os.chdir(old)
        assert str(e.value) in p.stderr
        return
    assert p.returncode in (0, 1, 2), p.stderr
    old = os.getcwd()
    os.chdir(ROOT)
    try:
        r = hovalid.certify_file(path)
    finally:
        os.chdir(old)
    assert rows_of(r) == csv_rows(parse_csv(csv))
    assert r.exit_status() == p.returncode
    import json
    j = json.loads(p.stdout)
    s = r.summary()
    for k, v in s.items():
        if k == "types":
            for name, counts in v.items():
                assert {kk: j["types"][name][kk] for kk in counts} == counts
            assert set(v) == set(j["types"])
        elif k in ("jmin_lower", "jmin_upper"):
            assert (v is None and j[k] is None) or abs(v - j[k]) <= 1e-15 * max(1.0, abs(v)), k
        else:
            assert j[k] == v, k


def test_every_type_covered():
    """the files above hold every element type hovalid certifies from files"""
    seen = set()
    for rel in FILES:
        try:
            r = hovalid.certify_file(os.path.join(DATA, rel), budget=64)
        except (hovalid.FormatError, OSError):
            continue
        seen |= set(r.type_name[r.verdict != hovalid.SKIPPED])
    for t in ("tri6", "tri10", "quad8", "quad9", "quad16", "tet10", "tet20", "hex20", "hex27", "hex64",
              "prism15", "prism18"):
        assert t in seen, t


def test_certify_arrays_equal_file():
    """certify(points, cells, type) on each type's block of a file = certify_file's results there"""
    for rel in ("box-tet10-perturbed.msh", "disk-tri10-perturbed.msh", "cube-hex27-perturbed.msh",
                "slab-prism18-perturbed.msh", "families-3d.msh", "quad8.msh", "square-quad9-perturbed.msh"):
        m = hovalid.read(os.path.join(DATA, rel))
        full = hovalid.certify_mesh(m)
        for g, (tags, conn) in m.cells().items():
            sel = m.gmsh_type == g
            if np.all(full.verdict[sel] == hovalid.SKIPPED):
                continue
            r = hovalid.certify(m.points, conn, g)
            for k in ("verdict", "status", "jmin_lower", "jmin_upper", "witness_ref", "subdomains"):
                assert np.array_equal(getattr(r, k), getattr(full, k)[sel]), (rel, g, k)


def test_names_and_orders():
    pts = np.array([[0, 0], [1, 0], [0, 1], [0.5, 0], [0.5, 0.5], [0, 0.5]], float)
    for t in (9, "triangle6", "tri6", "Triangle 6", "TRIANGLE6"):
        assert hovalid.certify(pts, [[0, 1, 2, 3, 4, 5]], t).verdict[0] == hovalid.VALID
    assert hovalid.certify(pts, [[0, 1, 2, 3, 4, 5]], "triangle", order=2).verdict[0] == hovalid.VALID
    r = hovalid.certify(pts, [[0, 2, 1, 5, 4, 3]], "tri6")
    assert r.verdict[0] == hovalid.INVALID and hovalid.STATUSES[r.status[0]] == "reversed"
    with pytest.raises(ValueError, match="needs 3"):  # meshio's "triangle": linear
        hovalid.certify(pts, [[0, 1, 2, 3, 4, 5]], "triangle")
    with pytest.raises(ValueError, match="order 2, not 3"):
        hovalid.certify(pts, [[0, 1, 2, 3, 4, 5]], "tri6", order=3)


def test_vtk_node_order():
    """node_order='vtk' on cells in VTK order (the inverse of the reader's permutation) gives
    the Gmsh-ordered results, for every type with a VTK cell"""
    for rel in ("box-tet10-perturbed.msh", "cube-hex27-perturbed.msh", "slab-prism18-perturbed.msh",
                "families-3d.msh", "quad8.msh", "square-quad9-perturbed.msh", "cgns/hex64.msh",
                "cgns/tet20.msh", "cgns/quad16.msh", "cgns/tri10.msh"):
        m = hovalid.read(os.path.join(DATA, rel))
        for g, (tags, conn) in m.cells().items():
            perm = hovalid._VTK_PERM.get(g)
            if perm is None or hovalid._TYPES[g][1] < m.dim:
                continue
            vtk = conn[:, perm]  # VTK point k is Gmsh node perm[k]
            a = hovalid.certify(m.points, conn, g)
            b = hovalid.certify(m.points, vtk, g, node_order="vtk")
            same_results(a, b)
            if not np.array_equal(perm, np.arange(len(perm))):
                c = hovalid.certify(m.points, vtk, g)  # taken as Gmsh order: other elements
                assert not np.array_equal(a.jmin_lower, c.jmin_lower)


def test_bezier_and_weights():
    """a Bezier triangle: weights need basis='bezier'; a weight <= 0 gives badweight"""
    pts = np.array([[0, 0], [1, 0], [0, 1], [0.5, 0], [0.5, 0.5], [0, 0.5]], float)
    cells = [[0, 1, 2, 3, 4, 5]]
    assert hovalid.certify(pts, cells, "tri6", basis="bezier").verdict[0] == hovalid.VALID
    r = hovalid.certify(pts, cells, "tri6", basis="bezier", weights=np.ones(6))
    assert r.verdict[0] == hovalid.VALID
    r = hovalid.certify(pts, cells, "tri6", basis="bezier", weights=[1, 1, 1, 1, -1, 1])
    assert hovalid.STATUSES[r.status[0]] == "badweight"
    with pytest.raises(ValueError, match="bezier"):
        hovalid.certify(pts, cells, "tri6", weights=np.ones(6))
    with pytest.raises(ValueError, match="one per point"):
        hovalid.certify(pts, cells, "tri6", basis="bezier", weights=np.ones(5))
    with pytest.raises(ValueError, match="pyramid|Pyramid"):
        hovalid.certify(np.zeros((5, 3)), [[0, 1, 2, 3, 4]], "pyramid", order=1, basis="bezier")


def test_bad_arrays():
    pts = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], float)
    good = np.array([[0, 1, 2], [1, 3, 2]])
    keep_p, keep_c = pts.copy(), good.copy()
    assert hovalid.certify(pts, good, "triangle").all_valid
    assert hovalid.certify(pts, good, "triangle", node_order="vtk").all_valid
    assert np.array_equal(pts, keep_p) and np.array_equal(good, keep_c)  # the caller's arrays are not written
    with pytest.raises(ValueError, match=r"element 1: node index 4 out of range"):
        hovalid.certify(pts, [[0, 1, 2], [1, 4, 2]], "triangle")
    with pytest.raises(ValueError, match=r"element 1: node index -1"):
        hovalid.certify(pts, [[0, 1, 2], [1, -1, 2]], "triangle")
    with pytest.raises(ValueError, match="integer"):
        hovalid.certify(pts, good.astype(float), "triangle")
    with pytest.raises(ValueError, match="shape"):
        hovalid.certify(pts, good.reshape(-1), "triangle")
    with pytest.raises(ValueError, match="needs 3"):
        hovalid.certify(pts, [[0, 1, 2, 3]], "triangle")
    with pytest.raises(ValueError, match="shape"):
        hovalid.certify(pts.reshape(-1), good, "triangle")
    with pytest.raises(ValueError, match="real numbers"):
        hovalid.certify(pts.astype(complex), good, "triangle")
    with pytest.raises(ValueError, match="real numbers"):
        hovalid.certify(np.array([["a", "b"]] * 4), good, "triangle")
    bad = pts.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match=r"element 1: node 3 has a coordinate that is NaN"):
        hovalid.certify(bad, good, "triangle")
    assert hovalid.certify(bad, good[:1], "triangle").all_valid  # the NaN node is not used
    bad[3, 1] = np.inf
    with pytest.raises(ValueError, match=r"element 1: node 3"):
        hovalid.certify(bad, good, "triangle")
    with pytest.raises(ValueError, match="unknown"):
        hovalid.certify(pts, good, "trianglez")
    with pytest.raises(ValueError, match="not supported"):
        hovalid.certify(pts, good, 1)  # a line
    with pytest.raises(ValueError, match="3D element"):
        hovalid.certify(pts, [[0, 1, 2, 3]], "tetra")
    with pytest.raises(ValueError, match="exact"):
        hovalid.certify(pts, good, "triangle", exact="sometimes")
    with pytest.raises(ValueError, match="budget"):
        hovalid.certify(pts, good, "triangle", budget=0)
    with pytest.raises(ValueError, match="threads"):
        hovalid.certify(pts, good, "triangle", threads=-1)
    with pytest.raises(ValueError, match="node_order"):
        hovalid.certify(pts, good, "triangle", node_order="abaqus")
    # a hand-built Mesh with a wrong node count is an error, not skipped
    m = hovalid.Mesh(np.c_[pts, np.zeros(4)], [2, 2], [1, 2], [0, 3, 5], [0, 1, 2, 1, 3])
    with pytest.raises(ValueError, match=r"element 1 \(tag 2\): Triangle 3 needs 3 nodes, has 2"):
        hovalid.certify_mesh(m)
    # empty input: no elements, no error
    r = hovalid.certify(pts, np.zeros((0, 3), int), "triangle")
    assert len(r) == 0 and r.summary()["elements"] == 0


def bad_tables():
    out = []
    for t in sorted(glob.glob(os.path.join(DATA, "bad", "*_errors.txt"))):
        if "exodus" in t and not hovalid.have_exodus():
            continue
        with open(t) as f:
            for line in f:
                line = line.rstrip("\n")
                if not line or line.startswith("#"):
                    continue
                name, want = line.split("\t", 1)
                out.append((name, want))
    return out


@pytest.mark.parametrize("name,want", bad_tables())
def test_bad_files(name, want):
    """every hostile file of tests/data/bad: FormatError (or OSError) with the reader's
    "file:line: message", as the CLI prints it"""
    path = os.path.join(DATA, "bad", name)
    with pytest.raises((hovalid.FormatError, OSError)) as e:
        hovalid.certify_file(path)
    assert want in str(e.value)
    if isinstance(e.value, hovalid.FormatError):
        assert e.value.filename == path
        if want.startswith(name + ":") and want[len(name) + 1:].split(":")[0].isdigit():
            assert e.value.line == int(want[len(name) + 1:].split(":")[0])


def test_format_error_parts(tmp_path):
    f = tmp_path / "x.msh"
    f.write_text("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\nbroken\n")
    with pytest.raises(hovalid.FormatError) as e:
        hovalid.read(f)
    assert str(e.value).startswith(f"{f}:")
    assert isinstance(e.value.line, int) and e.value.reason
    assert isinstance(e.value, ValueError)
    with pytest.raises(OSError):
        hovalid.read(tmp_path / "missing.msh")
    g = tmp_path / "notes.txt"
    g.write_text("hello\n")
    with pytest.raises(hovalid.FormatError):
        hovalid.read(g)


def big_mesh(n=200000):
    """n copies of a valid and a tangled P2 tetrahedron (through the same nodes)"""
    m = hovalid.read(os.path.join(DATA, "box-tet10-perturbed.msh"))
    tags, conn = m.cells()[11]
    r = hovalid.certify(m.points, conn, 11)
    pick = [int(np.flatnonzero(r.verdict == 0)[0]), int(np.flatnonzero(r.verdict == 1)[0])]
    return m.points, np.tile(conn[pick], (n // 2, 1))


def test_threads_identical():
    for rel in ("box-tet10-perturbed.msh", "slab-prism18-perturbed.msh", "families-3d.msh",
                "mfem-tiny-weight.mesh", "vtk/bezier-hex-p2-bin-rational.vtu"):
        a = hovalid.certify_file(os.path.join(DATA, rel), threads=1)
        b = hovalid.certify_file(os.path.join(DATA, rel), threads=2)
        same_results(a, b)
    pts, cells = big_mesh(20000)
    same_results(hovalid.certify(pts, cells, 11, threads=1), hovalid.certify(pts, cells, 11, threads=2))


def test_gil_released():
    """while one thread certifies, another runs Python code"""
    pts, cells = big_mesh()
    done = threading.Event()
    out = {}

    def work():
        out["r"] = hovalid.certify(pts, cells, 11, threads=1)
        done.set()

    count = 0
    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        count += 1
    t.join()
    assert len(out["r"]) == len(cells)
    assert count > 1000, count


def test_help_explains():
    doc = hovalid.certify.__doc__
    for w in ("valid", "invalid", "undecided", "jmin_lower", "witness_ref", "proved"):
        assert w in doc
    assert hovalid.have_gmp()


def test_python_m_runs_cli(tmp_path):
    p = run_cli("--version")
    assert p.returncode == 0 and p.stdout.startswith("hovalid ")
    p = run_cli("--json", "-j", "1", os.path.join(DATA, "box-tet10-perturbed.msh"))
    assert p.returncode == 1 and '"invalid": 130' in p.stdout
    p = run_cli(os.path.join(DATA, "bad", "bad-section.msh"))
    assert p.returncode == 3 and "bad-section.msh:10: expected $EndNodes" in p.stderr and not p.stdout
    p = run_cli()
    assert p.returncode == 3


def test_nurbs():
    r = hovalid.certify_file(os.path.join(DATA, "mfem-v11-spacing.mesh"))
    assert r.summary()["valid"] == 2
    assert str(r.element[0]).startswith("patch:1:")


# ---- meshio ------------------------------------------------------------------------

try:
    import meshio
except ImportError:  # pragma: no cover
    meshio = None
need_meshio = pytest.mark.skipif(meshio is None, reason="meshio is not installed (pip install meshio)")

# meshio writes these to .vtu (its other types have no VTK cell); wedge18: meshio 5.3's
# Gmsh reader does not reorder Gmsh's 18-node prism into VTK's (it does tetra10, hexahedron20
# and 27, wedge15), so its msh -> vtu conversion of that type is wrong: compared through
# hovalid's own VTK file below instead.
MSH_FOR_MESHIO = ["box-tet10-perturbed.msh", "box-tet10-v41-bin.msh", "cube-hex27-perturbed.msh",
                  "square-quad9-perturbed.msh", "quad8.msh", "vtk/pair-wedge6.msh"]


@need_meshio
@pytest.mark.parametrize("rel", MSH_FOR_MESHIO)
def test_meshio_roundtrip(rel, tmp_path):
    """msh -> meshio -> .vtu (VTK order) -> meshio -> certify_meshio = certify_file(msh), and
    = certify_file(the .vtu) through hovalid's own VTK reader"""
    src = os.path.join(DATA, rel)
    m = meshio.read(src)
    keep = [c for c in m.cells if c.type in hovalid._MESHIO_VTK and hovalid._MESHIO_VTK[c.type] not in (1, 3, 21)]
    m = meshio.Mesh(m.points, keep)
    vtu = str(tmp_path / "m.vtu")
    meshio.write(vtu, m, binary=True, compression=None)  # hovalid reads uncompressed base64
    back = meshio.read(vtu)
    r = hovalid.certify_meshio(back)
    f = hovalid.certify_file(src)
    a, b = r.verdict != hovalid.SKIPPED, f.verdict != hovalid.SKIPPED
    assert np.count_nonzero(a) == np.count_nonzero(b) > 0
    for k in ("verdict", "status", "jmin_lower", "jmin_upper", "witness_ref", "subdomains", "exact"):
        assert np.array_equal(getattr(r, k)[a], getattr(f, k)[b]), (rel, k)
    if "wedge" not in rel:  # meshio writes its wedges mirrored (from_meshio's docstring)
        same_results(r, hovalid.certify_file(vtu))


@need_meshio
@pytest.mark.parametrize("rel", ["vtk/pair-wedge18.vtu", "vtk/pair-lagrange-wedge-p2.vtu",
                                 "vtk/lagrange-tet-p2-ascii.vtu", "vtk/lagrange-tet-p3-bin.vtu",
                                 "vtk/lagrange-hex-p2-ascii.vtu", "vtk/lagrange-quad-p3-ascii.vtu",
                                 "vtk/lagrange-tri-p4-ascii.vtu", "vtk/lagrange-wedge-p2-bin.vtu"])
def test_meshio_reads_vtk(rel):
    """meshio's reading of a .vtu (classic and VTK_LAGRANGE_* cells) = hovalid's, and where
    the .msh twin exists, = certify_file(twin)"""
    src = os.path.join(DATA, rel)
    try:
        mm = meshio.read(src)
    except (SystemExit, Exception) as e:  # meshio 5.3 reads no Bezier and not every Lagrange cell
        pytest.skip(f"meshio cannot read {rel}: {e!r}")
    r = hovalid.certify_meshio(mm)
    same_results(r, hovalid.certify_file(src))
    twin = src[:-4] + ".msh"
    if os.path.exists(twin):
        f = hovalid.certify_file(twin)
        cert = f.verdict != hovalid.SKIPPED
        for k in ("verdict", "status", "jmin_lower", "jmin_upper", "witness_ref", "subdomains"):
            assert np.array_equal(getattr(r, k)[r.verdict != hovalid.SKIPPED], getattr(f, k)[cert]), (rel, k)


@need_meshio
def test_meshio_gmsh_order_types():
    """meshio's types without a VTK cell (triangle10) stay in Gmsh order: meshio.read of a .msh
    gives certify_file's results"""
    for rel in ("disk-tri10-perturbed.msh", "order5/disk-tri21.msh", "order5/disk-quad25.msh",
                "order5/disk-quad36.msh", "order5/ball-tet56.msh", "order5/cube-hex125.msh",
                "prism3/cyl-prism40.msh", "prism3/cyl-prism75.msh"):
        src = os.path.join(DATA, rel)
        r = hovalid.certify_meshio(meshio.read(src))
        f = hovalid.certify_file(src)
        a, b = r.verdict != hovalid.SKIPPED, f.verdict != hovalid.SKIPPED
        assert a.sum() == b.sum() > 0, rel
        for k in ("verdict", "status", "jmin_lower", "jmin_upper", "witness_ref"):
            assert np.array_equal(getattr(r, k)[a], getattr(f, k)[b]), (rel, k)


@need_meshio
def test_meshio_bad():
    pts = np.zeros((4, 3))
    with pytest.raises(ValueError, match=r"cell block 0 \(tetra\): element 0: node index 7"):
        hovalid.certify_meshio(meshio.Mesh(pts, [("tetra", np.array([[0, 1, 2, 7]]))]))
    with pytest.raises(ValueError, match=r"cell block 1 \(tetra10\)"):
        hovalid.certify_meshio(meshio.Mesh(pts, [("tetra", np.array([[0, 1, 2, 3]])),
                                                 ("tetra10", np.array([[0, 1, 2, 3]]))]))


# ---- gmsh ---------------------------------------------------------------------------

try:
    import gmsh
except (ImportError, OSError):  # pragma: no cover (the pip package needs some X libraries)
    gmsh = None
need_gmsh = pytest.mark.skipif(gmsh is None, reason="the gmsh package is not installed (pip install gmsh)")


@pytest.fixture
def gmsh_session():
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    yield gmsh
    gmsh.finalize()


def same_by_tag(r, f, subset=False):
    """results of certify_gmsh_model and certify_file, matched by element tag (subset: the
    file's elements that Gmsh kept)"""
    a = r.verdict != hovalid.SKIPPED
    b = f.verdict != hovalid.SKIPPED
    if subset:
        b &= np.isin(f.element, r.element[a])
    assert np.count_nonzero(a) > 0
    ia, ib = np.argsort(r.element[a]), np.argsort(f.element[b])
    assert np.array_equal(r.element[a][ia], f.element[b][ib])
    for k in ("verdict", "status", "jmin_lower", "jmin_upper", "witness_ref", "subdomains"):
        assert np.array_equal(getattr(r, k)[a][ia], getattr(f, k)[b][ib]), k


@need_gmsh
@pytest.mark.parametrize("rel", ["box-tet10-perturbed.msh", "cube-hex27-perturbed.msh", "slab-prism18-perturbed.msh",
                                 "disk-tri10-perturbed.msh", "families-3d.msh"])
def test_gmsh_model_of_file(rel, gmsh_session):
    src = os.path.join(DATA, rel)
    gmsh.open(src)
    # Gmsh 4.15 keeps none of the pyramids of orders 2-4 (types 14, 19, 118) of families-3d.msh
    same_by_tag(hovalid.certify_gmsh_model(), hovalid.certify_file(src), subset=rel == "families-3d.msh")


@need_gmsh
def test_gmsh_model_meshed(gmsh_session, tmp_path):
    """a model meshed in memory: the same as the .msh file it writes; dim selects elements"""
    gmsh.model.add("b")
    gmsh.model.occ.addSphere(0, 0, 0, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5)
    gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(3)
    r = hovalid.certify_gmsh_model()
    out = str(tmp_path / "b.msh")
    gmsh.option.setNumber("Mesh.Binary", 1)  # ASCII .msh has 16 digits: not every double
    gmsh.write(out)
    same_by_tag(r, hovalid.certify_file(out))
    r3 = hovalid.certify_gmsh_model(dim=3)
    assert len(r3) == np.count_nonzero(r.verdict != hovalid.SKIPPED)
    assert set(r3.type_name) == {"tet20"}
    r2 = hovalid.certify_gmsh_model(dim=2)  # the surface triangles alone: certified as surfaces
    assert r2.summary()["surface_elements"] == len(r2) > 0
