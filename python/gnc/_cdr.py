"""CDR messages of the run logs (``log_encoding = "cdr"``), decoded with numpy.

A run log's CDR channel has a flat ROS 2 ``.msg`` schema (schema encoding ``ros2msg``):
``type name`` or ``type[N] name`` lines of ``float64``, ``uint8/16/32/64``, ``int8/16/32/64``,
``float32`` and ``bool``. Every message is the 4-byte encapsulation header ``00 01 00 00``
(plain CDR, little endian) followed by the fields, each primitive aligned to its own size
from the end of the header, fixed arrays without a length. All messages of such a channel
have the same length, so a channel decodes in one ``numpy.frombuffer`` call.
"""

from typing import Dict, List, Optional, Tuple

import numpy as np

CDR_HEADER_LE = b"\x00\x01\x00\x00"

_PRIMITIVES = {
    "float64": "<f8",
    "float32": "<f4",
    "uint64": "<u8",
    "int64": "<i8",
    "uint32": "<u4",
    "int32": "<i4",
    "uint16": "<u2",
    "int16": "<i2",
    "uint8": "u1",
    "byte": "u1",
    "int8": "i1",
    "bool": "?",
}


def parse_ros2msg(text: str) -> Optional[List[Tuple[str, str, Optional[int]]]]:
    """``[(name, primitive, count or None)]`` of a flat ``.msg`` definition, or ``None`` if
    it has a field this reader does not lay out (strings, sequences, nested types)."""
    fields = []
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) != 2 or "=" in line:
            return None
        ty, name = parts
        count: Optional[int] = None
        if "[" in ty:
            ty, _, rest = ty.partition("[")
            if not rest.endswith("]") or not rest[:-1].isdigit():
                return None
            count = int(rest[:-1])
        if ty not in _PRIMITIVES:
            return None
        fields.append((name, ty, count))
    return fields


def cdr_dtype(fields: List[Tuple[str, str, Optional[int]]]) -> np.dtype:
    """The numpy structured dtype of one whole message (header included) with the CDR
    alignment: a primitive of size s starts at a multiple of s counted after the header."""
    names, formats, offsets = [], [], []
    offset = 0
    for name, ty, count in fields:
        base = np.dtype(_PRIMITIVES[ty])
        size = base.itemsize
        offset = -(-offset // size) * size
        names.append(name)
        formats.append((base, (count,)) if count is not None else base)
        offsets.append(len(CDR_HEADER_LE) + offset)
        offset += size * (count if count is not None else 1)
    return np.dtype(
        {
            "names": names,
            "formats": formats,
            "offsets": offsets,
            "itemsize": len(CDR_HEADER_LE) + offset,
        }
    )


def decode_channel(schema_text: str, payloads: List[bytes]) -> Optional[Dict[str, np.ndarray]]:
    """The fields of every message of a CDR channel as arrays (one row per message), or
    ``None`` if the schema is not flat and fixed-size.

    Raises
    ------
    ValueError
        A message that is not little-endian plain CDR or not the schema's length.
    """
    fields = parse_ros2msg(schema_text)
    if fields is None:
        return None
    dtype = cdr_dtype(fields)
    for i, p in enumerate(payloads):
        if len(p) != dtype.itemsize or p[:4] != CDR_HEADER_LE:
            raise ValueError(
                f"CDR message {i}: {len(p)} bytes starting {p[:4]!r}; the schema gives "
                f"{dtype.itemsize} bytes after the header {CDR_HEADER_LE!r}"
            )
    rows = np.frombuffer(b"".join(payloads), dtype=dtype)
    out = {}
    for name, _, _ in fields:
        col = rows[name]
        # Integers as int64 and numbers as float64, as the JSON logs read.
        if col.dtype.kind in "ui":
            col = col.astype(np.int64)
        elif col.dtype.kind == "f":
            col = col.astype(np.float64)
        else:
            col = np.array(col)
        out[name] = col
    return out
