"""Point fields of VTK XML unstructured-grid files as meshfree writes them (appended raw data,
zlib-compressed, UInt32 headers), read with the Python standard library only, for the CLI
tests. `fields(path)` reads a .vtu, or a .pvtu's pieces joined in order, and returns
{"Points": [(x, y, z), ...], name: [value or tuple, ...]} for every Float64 point array.
Run as a script, `vtu_fields.py A B NAME TOL` checks that field NAME of A and B agrees at every
point (matched by coordinates) to TOL relative to the field's largest magnitude."""
import os
import re
import struct
import sys
import zlib


def _arrays(path):
    raw = open(path, "rb").read()
    start = raw.index(b"<AppendedData")
    data = raw[raw.index(b"_", start) + 1:]
    head = raw[:start].decode("latin-1")
    if 'header_type="UInt32"' not in head or "vtkZLibDataCompressor" not in head:
        raise ValueError(f"{path}: not UInt32 headers with zlib compression")
    out = {}
    for m in re.finditer(r"<DataArray ([^>]*)>", head):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        if attrs.get("type") != "Float64" or "offset" not in attrs:
            continue
        at = int(attrs["offset"].strip())
        blocks = struct.unpack_from("<I", data, at)[0]
        sizes = struct.unpack_from(f"<{3 + blocks}I", data, at)
        pos = at + 4 * (3 + blocks)
        payload = b""
        for size in sizes[3:]:
            payload += zlib.decompress(data[pos:pos + size])
            pos += size
        values = struct.unpack(f"<{len(payload) // 8}d", payload)
        k = int(attrs.get("NumberOfComponents", "1"))
        out[attrs["Name"]] = list(values) if k == 1 else [values[i:i + k] for i in range(0, len(values), k)]
    return out


def fields(path):
    if not path.endswith(".pvtu"):
        return _arrays(path)
    text = open(path).read()
    joined = {}
    for piece in re.findall(r'<Piece Source="([^"]+)"', text):
        for name, values in _arrays(os.path.join(os.path.dirname(path), piece)).items():
            joined.setdefault(name, []).extend(values)
    return joined


def largest_difference(a, b, name):
    """Largest |a - b| of field `name` over the points, matched by coordinates, relative to
    the largest |a|; raises if the point sets differ."""
    fa, fb = fields(a), fields(b)
    key = lambda p: tuple(round(c, 9) for c in p)
    at_b = {key(p): v for p, v in zip(fb["Points"], fb[name])}
    if len(at_b) != len(fa["Points"]) or len(fb["Points"]) != len(fa["Points"]):
        raise ValueError(f"{a} has {len(fa['Points'])} points, {b} {len(fb['Points'])}")
    scale = max(abs(v) for v in fa[name]) or 1.0
    return max(abs(v - at_b[key(p)]) for p, v in zip(fa["Points"], fa[name])) / scale


if __name__ == "__main__":
    a, b, name, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    d = largest_difference(a, b, name)
    print(f"{os.path.basename(a)} / {os.path.basename(b)}: {name} differs by at most {d:.2e} (relative)")
    sys.exit(0 if d <= tol else 1)
