"""Point fields of VTK XML unstructured-grid files as meshfree writes them (appended raw data,
zlib-compressed, UInt32 headers), read with the Python standard library only, for the CLI
tests. `fields(path)` reads a .vtu, or a .pvtu's pieces joined in order, and returns
{"Points": [(x, y, z), ...], name: [value or tuple, ...]} for every Float64 point array, each
node once: the points a piece holds as copies of other pieces' nodes (vtkGhostType's duplicate
bit) are left out. `cells(path)` gives every cell of the pieces as its points' coordinates.
Run as a script, `vtu_fields.py A B NAME TOL` checks that field NAME of A and B agrees at every
point (matched by coordinates) to TOL relative to the field's largest magnitude;
`vtu_fields.py --tiling FILE MEASURE CELLS` checks that FILE's cells (CELLS of them) each have a
positive measure and together MEASURE (so the pieces tile the domain without a seam or an
overlap), that no node is owned twice, and that every copied point carries its owner's values."""
import os
import re
import struct
import sys
import zlib


_FORMATS = {"Float64": "d", "Int64": "q", "Int32": "i", "UInt8": "B"}


def _arrays(path, keep_ghosts=False):
    """Every array of the file by name (point data, Points, and the Cells' connectivity,
    offsets and types), and "vtkGhostType" applied unless keep_ghosts."""
    raw = open(path, "rb").read()
    start = raw.index(b"<AppendedData")
    data = raw[raw.index(b"_", start) + 1:]
    head = raw[:start].decode("latin-1")
    if 'header_type="UInt32"' not in head or "vtkZLibDataCompressor" not in head:
        raise ValueError(f"{path}: not UInt32 headers with zlib compression")
    out = {}
    for m in re.finditer(r"<DataArray ([^>]*)>", head):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        code = _FORMATS.get(attrs.get("type"))
        if code is None or "offset" not in attrs:
            continue
        at = int(attrs["offset"].strip())
        blocks = struct.unpack_from("<I", data, at)[0]
        sizes = struct.unpack_from(f"<{3 + blocks}I", data, at)
        pos = at + 4 * (3 + blocks)
        payload = b""
        for size in sizes[3:]:
            payload += zlib.decompress(data[pos:pos + size])
            pos += size
        values = struct.unpack(f"<{len(payload) // struct.calcsize(code)}{code}", payload)
        k = int(attrs.get("NumberOfComponents", "1"))
        out[attrs["Name"]] = list(values) if k == 1 else [values[i:i + k] for i in range(0, len(values), k)]
    if keep_ghosts or "vtkGhostType" not in out:
        return out
    own = [g & 1 == 0 for g in out["vtkGhostType"]]
    n = len(own)
    return {name: [v for v, o in zip(values, own) if o] if len(values) == n and name not in ("connectivity", "offsets", "types")
            else values for name, values in out.items() if name != "vtkGhostType"}


def _pieces(path):
    if not path.endswith(".pvtu"):
        return [path]
    text = open(path).read()
    return [os.path.join(os.path.dirname(path), p) for p in re.findall(r'<Piece Source="([^"]+)"', text)]


def fields(path):
    joined = {}
    for piece in _pieces(path):
        for name, values in _arrays(piece).items():
            if name not in ("connectivity", "offsets", "types"):
                joined.setdefault(name, []).extend(values)
    return joined


def cells(path):
    """Every cell of the pieces, as the list of its points' coordinates."""
    out = []
    for piece in _pieces(path):
        a = _arrays(piece, keep_ghosts=True)
        points, conn, offsets = a["Points"], a["connectivity"], a["offsets"]
        begin = 0
        for end in offsets:
            out.append([points[i] for i in conn[begin:end]])
            begin = end
    return out


def measure(cell):
    """Length, area or volume of a segment, triangle or tetrahedron (signed for 2D and 3D)."""
    p = cell
    d = [[p[k][c] - p[0][c] for c in range(3)] for k in range(1, len(p))]
    if len(p) == 2:
        return sum(c * c for c in d[0]) ** 0.5
    if len(p) == 3:
        return 0.5 * (d[0][0] * d[1][1] - d[0][1] * d[1][0])
    a, b, c = d
    return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0


def tiling(path, expected_measure, expected_cells):
    """The checks of --tiling; returns a line saying what was found, raises on a failure."""
    all_cells = cells(path)
    sizes = [measure(c) for c in all_cells]
    if len(all_cells) != expected_cells:
        raise ValueError(f"{path}: {len(all_cells)} cells, expected {expected_cells}")
    if min(sizes) <= 0:
        raise ValueError(f"{path}: a cell of measure {min(sizes)}")
    if abs(sum(sizes) - expected_measure) > 1e-12 * expected_measure:
        raise ValueError(f"{path}: the cells measure {sum(sizes)}, the domain {expected_measure}")
    key = lambda p: tuple(round(c, 9) for c in p)
    owned = fields(path)
    at = {}
    for i, p in enumerate(owned["Points"]):
        if key(p) in at:
            raise ValueError(f"{path}: the node {p} is owned by two pieces")
        at[key(p)] = i
    copies = 0
    for piece in _pieces(path):
        a = _arrays(piece, keep_ghosts=True)
        n_points = len(a["Points"])
        for i, g in enumerate(a.get("vtkGhostType", [])):
            if g & 1 == 0:
                continue
            copies += 1
            j = at[key(a["Points"][i])]
            for name, values in a.items():
                if name in owned and name != "Points" and len(values) == n_points and values[i] != owned[name][j]:
                    raise ValueError(f"{piece}: the copy of node {a['Points'][i]} has {name} {values[i]}, its owner {owned[name][j]}")
    return f"{len(all_cells)} cells of total measure {sum(sizes):.15g}, {len(at)} nodes, {copies} copies across the seams"


def largest_difference(a, b, name):
    """Largest |a - b| of field `name` over the points, matched by coordinates, relative to
    the largest |a| (of a vector field: per component, relative to the largest component);
    raises if the point sets differ."""
    fa, fb = fields(a), fields(b)
    key = lambda p: tuple(round(c, 9) for c in p)
    at_b = {key(p): v for p, v in zip(fb["Points"], fb[name])}
    if len(at_b) != len(fa["Points"]) or len(fb["Points"]) != len(fa["Points"]):
        raise ValueError(f"{a} has {len(fa['Points'])} points, {b} {len(fb['Points'])}")
    parts = lambda v: v if isinstance(v, tuple) else (v,)
    scale = max(abs(c) for v in fa[name] for c in parts(v)) or 1.0
    return max(abs(x - y) for p, v in zip(fa["Points"], fa[name])
               for x, y in zip(parts(v), parts(at_b[key(p)]))) / scale


if __name__ == "__main__":
    if sys.argv[1] == "--tiling":
        print(f"{os.path.basename(sys.argv[2])}: {tiling(sys.argv[2], float(sys.argv[3]), int(sys.argv[4]))}")
        sys.exit(0)
    a, b, name, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    d = largest_difference(a, b, name)
    print(f"{os.path.basename(a)} / {os.path.basename(b)}: {name} differs by at most {d:.2e} (relative)")
    sys.exit(0 if d <= tol else 1)
