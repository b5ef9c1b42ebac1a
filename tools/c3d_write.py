"""A small C3D writer (Intel byte order, floating-point data), standard library only: enough for the
shipped sample (tools/make_samples.py) and the hostile corpus (tools/make_hostile_corpus.py).
It is written from the C3D format description (c3d.org), independently of the service's reader
(formats/c3d_file.cpp), so that the two check each other.

A file: block 1 the header, then the parameter section (groups POINT, ANALOG, FORCE_PLATFORM and
their parameters), then one record per frame: each point's x, y, z and residual, then the analog
channels' samples of that frame (analog_per_frame of them, channel fastest).
"""
import math
import struct

BLOCK = 512


def _param(name, group_id, type_code, dims, data):
    """One parameter record without its offset word: (name, id, body after the offset)."""
    body = struct.pack("<bB", type_code, len(dims)) + bytes(dims) + data + b"\x00"  # no description
    return name, group_id, body


def _chars(name, group_id, strings, width=None):
    width = width or max([1] + [len(s) for s in strings])
    data = b"".join(s.ljust(width).encode("ascii") for s in strings)
    return _param(name, group_id, -1, [width, len(strings)], data)


def _string(name, group_id, s):
    return _param(name, group_id, -1, [len(s)], s.encode("ascii"))


def _int(name, group_id, value):
    return _param(name, group_id, 2, [], struct.pack("<h", value))


def _ints(name, group_id, values, dims=None):
    return _param(name, group_id, 2, dims or [len(values)], struct.pack(f"<{len(values)}h", *values))


def _float(name, group_id, value):
    return _param(name, group_id, 4, [], struct.pack("<f", value))


def _floats(name, group_id, values, dims=None):
    return _param(name, group_id, 4, dims or [len(values)], struct.pack(f"<{len(values)}f", *values))


def _records(groups, params):
    """The parameter section's records, each offset word pointing at the next; the last is 0."""
    items = [(name, -gid, struct.pack("<B", 0)) for gid, name in groups] + params
    out = b""
    for k, (name, gid, body) in enumerate(items):
        offset = 0 if k == len(items) - 1 else 2 + len(body)
        out += struct.pack("<bb", len(name), gid) + name.encode("ascii") + struct.pack("<h", offset) + body
    return out


def c3d_bytes(rate_hz, point_labels, frames, analog_labels=(), analog_units=(), analogs=(),
              analog_per_frame=1, plates=(), first_frame=1, point_units="mm"):
    """frames[i][p] = (x, y, z) in point_units, None for a gap; analogs[s][c] for sample
    s = frame * analog_per_frame + subframe; plates: dicts with type, corners (4 x 3, point
    units), origin (3), channels (6, 1-based)."""
    n_points, n_frames = len(point_labels), len(frames)
    channels = len(analog_labels)
    scale = -0.1  # negative: floating-point data; 0.1 mm the residual's unit
    params = [
        _int("USED", 1, n_points), _float("SCALE", 1, scale), _float("RATE", 1, rate_hz),
        _int("DATA_START", 1, 0), _int("FRAMES", 1, n_frames),
        _chars("LABELS", 1, point_labels), _chars("DESCRIPTIONS", 1, [""] * n_points),
        _string("UNITS", 1, point_units),
        _int("USED", 2, channels), _float("RATE", 2, rate_hz * analog_per_frame),
        _float("GEN_SCALE", 2, 1.0),
    ]
    if channels:
        params += [_chars("LABELS", 2, list(analog_labels)), _chars("UNITS", 2, list(analog_units)),
                   _floats("SCALE", 2, [1.0] * channels), _ints("OFFSET", 2, [0] * channels)]
    params += [_int("USED", 3, len(plates))]
    if plates:
        params += [
            _ints("TYPE", 3, [p["type"] for p in plates]),
            _ints("ZERO", 3, [1, 0]),
            _floats("CORNERS", 3, [v for p in plates for c in p["corners"] for v in c], [3, 4, len(plates)]),
            _floats("ORIGIN", 3, [v for p in plates for v in p["origin"]], [3, len(plates)]),
            _ints("CHANNEL", 3, [c for p in plates for c in p["channels"]], [6, len(plates)]),
        ]
    groups = [(1, "POINT"), (2, "ANALOG"), (3, "FORCE_PLATFORM")]
    records = _records(groups, params)
    n_blocks = (4 + len(records) + BLOCK - 1) // BLOCK
    data_start = 2 + n_blocks
    # DATA_START is the sixth record of POINT: patch its value now that the size is known.
    params[3] = _int("DATA_START", 1, data_start)
    records = _records(groups, params)
    section = struct.pack("<BBBB", 1, 0x50, n_blocks, 84) + records
    section += b"\x00" * (n_blocks * BLOCK - len(section))

    header = bytearray(BLOCK)
    struct.pack_into("<BB", header, 0, 2, 0x50)
    struct.pack_into("<HHHHH", header, 2, n_points, channels * analog_per_frame, first_frame,
                     first_frame + n_frames - 1, 0)
    struct.pack_into("<f", header, 12, scale)
    struct.pack_into("<HH", header, 16, data_start, analog_per_frame)
    struct.pack_into("<f", header, 20, rate_hz)

    data = bytearray()
    for i, frame in enumerate(frames):
        for xyz in frame:
            if xyz is None or any(not math.isfinite(v) for v in xyz):
                data += struct.pack("<4f", 0.0, 0.0, 0.0, -1.0)
            else:
                data += struct.pack("<4f", xyz[0], xyz[1], xyz[2], 0.0)
        for s in range(i * analog_per_frame, (i + 1) * analog_per_frame):
            data += struct.pack(f"<{channels}f", *analogs[s]) if channels else b""
    data += b"\x00" * (-len(data) % BLOCK)
    return bytes(header) + section + bytes(data)


def plate_channels(force_on_body, cop, plate):
    """A type-2 plate's six channels (N, N mm) for the ground's force on the body (lab frame, N)
    applied at cop (lab frame, point units, on the plate's surface). The plate measures what
    presses on it, -force, in its own axes (from its corners: x = c1 - c2, y = c1 - c4, z down);
    its moments are about the transducer origin, ORIGIN below the surface centre."""
    c = plate["corners"]
    sub = lambda a, b: [a[k] - b[k] for k in range(3)]
    dot = lambda a, b: sum(a[k] * b[k] for k in range(3))
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    unit = lambda a: [v / math.sqrt(dot(a, a)) for v in a]
    x = unit(sub(c[0], c[1]))
    z = unit(cross(x, sub(c[0], c[3])))
    y = cross(z, x)
    centre = [sum(p[k] for p in c) / 4 for k in range(3)]
    f = [-v for v in force_on_body]
    f_plate = [dot(f, x), dot(f, y), dot(f, z)]
    r = sub(cop, centre)
    r_plate = [dot(r, x), dot(r, y), 0.0]
    m_surface = cross(r_plate, f_plate)
    # Moments about the transducer: M_O = M_surface - F x o, o the surface centre from the
    # transducer (plate z down, so o_z = -ORIGIN z).
    o = [-v for v in plate["origin"]]
    f_x_o = cross(f_plate, o)
    m = [m_surface[k] - f_x_o[k] for k in range(3)]
    return f_plate + m
