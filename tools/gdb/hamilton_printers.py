# SPDX-License-Identifier: MIT
# gdb pretty-printers for hamilton: quat<T> as "w + xi + yj + zk" with its rotation axis and angle,
# vec3<T> as "(x, y, z)", mat3<T> and mat4<T> as their rows, top to bottom.
#
# Load it from ~/.gdbinit (or a project's .gdbinit) with
#     source /usr/share/hamilton/gdb/hamilton_printers.py
# (the path is <prefix>/share/hamilton/gdb/ for another install prefix). Numbers are the shortest
# decimal that reads back to the same float or double; long double is printed by gdb itself.

import math
import re
import struct

import gdb
import gdb.printing


def _real(value):
    """The shortest decimal that reads back to value (float, double) or gdb's text (long double)."""
    code = value.type.strip_typedefs()
    x = float(value)
    if math.isnan(x):
        return "-nan" if math.copysign(1.0, x) < 0 else "nan"
    if math.isinf(x):
        return "-inf" if x < 0 else "inf"
    if code.sizeof == 4:
        for digits in range(1, 10):
            text = "%.*g" % (digits, x)
            if struct.unpack("f", struct.pack("f", float(text)))[0] == x:
                return text
    if code.sizeof == 8:
        text = repr(x).replace("e+", "e")
        return re.sub(r"\.0$", "", text)  # "4.0" -> "4", as hamilton's to_chars writes it
    return str(value)


def _term(value, unit):
    text = _real(value)
    if text.startswith("-"):
        return " - " + text[1:] + unit
    return " + " + text + unit


class QuatPrinter:
    """hamilton::quat<T>: w + xi + yj + zk  [angle about axis] (storage order is x, y, z, w)."""

    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        text = _real(v["w"]) + _term(v["x"], "i") + _term(v["y"], "j") + _term(v["z"], "k")
        w, x, y, z = (float(v[c]) for c in "wxyz")
        norm = math.sqrt(w * w + x * x + y * y + z * z)
        if not math.isfinite(norm) or norm == 0.0:
            return text + "  [not a rotation]"
        s = math.sqrt(x * x + y * y + z * z)
        if w < 0:  # q and -q are the same rotation: report the angle in [0, 180]
            w, x, y, z = -w, -x, -y, -z
        angle = math.degrees(2.0 * math.atan2(s, w))
        if s == 0.0:
            rotation = "identity rotation"
        else:
            rotation = "%.6g deg about (%.6g, %.6g, %.6g)" % (angle, x / s, y / s, z / s)
        if abs(norm - 1.0) > 1e-5:
            rotation += ", |q| = %.6g" % norm
        return text + "  [" + rotation + "]"


class Vec3Printer:
    """hamilton::vec3<T>: (x, y, z)."""

    def __init__(self, value):
        self.value = value

    def to_string(self):
        return "(" + ", ".join(_real(self.value[c]) for c in "xyz") + ")"


class MatPrinter:
    """hamilton::mat3<T>, mat4<T>: rows top to bottom, element (row, col) = data[col * n + row]."""

    def __init__(self, value, n):
        self.value = value
        self.n = n

    def to_string(self):
        data = self.value["data"]
        n = self.n
        rows = ("[" + ", ".join(_real(data[c * n + r]) for c in range(n)) + "]" for r in range(n))
        return "[" + ", ".join(rows) + "]"


def build_printer():
    printer = gdb.printing.RegexpCollectionPrettyPrinter("hamilton")
    printer.add_printer("quat", r"^hamilton::quat<.*>$", QuatPrinter)
    printer.add_printer("vec3", r"^hamilton::vec3<.*>$", Vec3Printer)
    printer.add_printer("mat3", r"^hamilton::mat3<.*>$", lambda v: MatPrinter(v, 3))
    printer.add_printer("mat4", r"^hamilton::mat4<.*>$", lambda v: MatPrinter(v, 4))
    return printer


def register(objfile=None):
    """Registers the printers for objfile, or for every program when objfile is None."""
    gdb.printing.register_pretty_printer(objfile, build_printer(), replace=True)


register(None)
