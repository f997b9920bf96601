#!/usr/bin/env python3
"""Writes the OpenCRG test files of tests/test_road.c (run from this folder).

Every file is made here from known functions, so that the tests know the exact heights:
  quad_*     z(u, v) = (u^2 + 2 v^2) / 32 on u = 0 ... 10 (step 0.5), v = -1.5 ... 1.5
             (step 0.5): every value is a multiple of 1/128, exact in 7 decimals and in
             single precision.
  bank_*     a flat grid on a reference line with heading, slope and banking channels.
  bad_*      one defect each (the test table names the line and the message).
"""
import math
import struct

U = [0.5 * i for i in range(21)]
V = [-1.5 + 0.5 * j for j in range(7)]


def quad(u, v):
    return (u * u + 2.0 * v * v) / 32.0


HEAD = """$CT
mfmc test file: {what}
$!**********************************************************************
$ROAD_CRG
REFERENCE_LINE_START_U   = 0.0
REFERENCE_LINE_END_U     = {end_u}
REFERENCE_LINE_INCREMENT = 0.5
{extra}$!**********************************************************************
$KD_Definition
#:{fmt}
U:reference line u,m,0,0.5
{channels}$!**********************************************************************
$$$$$$$$10$$$$$$$$20$$$$$$$$30$$$$$$$$40$$$$$$$$50$$$$$$$$60$$$$$$$$70$$$$$$$$80
"""

UNIFORM_V = """LONG_SECTION_V_RIGHT     = -1.5
LONG_SECTION_V_LEFT      = 1.5
LONG_SECTION_V_INCREMENT = 0.5
"""


def zchannels(explicit):
    if explicit:
        return "".join("D:long section at v = %.3f,m\n" % v for v in V)
    return "".join("D:long section %d,m\n" % (j + 1) for j in range(len(V)))


def text_rows(rows, width):
    per = 80 // width
    out = []
    for r in rows:
        for k in range(0, len(r), per):
            line = ""
            for x in r[k:k + per]:
                if x is None:
                    line += ("*missing*" + " " * width)[:width].rjust(width)
                elif width == 10:
                    line += "%10.7f" % x
                else:
                    line += "%20.12f" % x
            out.append(line)
    return "\n".join(out) + "\n"


def write(name, text, binary=b""):
    with open(name, "wb") as f:
        f.write(text.encode("latin-1"))
        f.write(binary)


quad_rows = [[quad(u, v) for v in V] for u in U]

write("quad_lrfi.crg", HEAD.format(what="quadratic grid, LRFI", end_u="10.0",
                                   extra=UNIFORM_V, fmt="LRFI", channels=zchannels(False))
      + text_rows(quad_rows, 10))
write("quad_ldfi_rotated.crg",
      HEAD.format(what="quadratic grid, LDFI, explicit v, line from (10, 5) at 0.5 rad",
                  end_u="10.0", fmt="LDFI", channels=zchannels(True),
                  extra="REFERENCE_LINE_START_X   = 10.0\nREFERENCE_LINE_START_Y   = 5.0\n"
                        "REFERENCE_LINE_START_PHI = 0.5\n")
      + text_rows(quad_rows, 20))
for fmt, code, size in (("KRBI", ">f", 4), ("KDBI", ">d", 8)):
    flat = [x for r in quad_rows for x in r]
    data = b"".join(struct.pack(code, x) for x in flat)
    pad = (-len(data)) % 80
    data += struct.pack(code, float("nan")) * (pad // size)
    write("quad_%s.crg" % fmt.lower(),
          HEAD.format(what="quadratic grid, " + fmt, end_u="10.0", extra=UNIFORM_V,
                      fmt=fmt, channels=zchannels(False)), data)
    if fmt == "KRBI":
        write("bad_binary_truncated.crg",
              HEAD.format(what="KRBI cut short", end_u="10.0", extra=UNIFORM_V, fmt=fmt,
                          channels=zchannels(False)), data[: len(data) // 2])

# heading 0.3 rad from (2, 1), slope 0.01, banking 0.02 + 0.001 i, zero grid, one missing
bank_rows = []
for i, u in enumerate(U):
    r = [0.3 if i else None, 0.01 if i else None, 0.02 + 0.001 * i] + [0.0] * len(V)
    if i == 4:
        r[3] = None  # right edge missing: takes the first valid height (0)
    bank_rows.append(r)
write("bank_phi_slope.crg",
      HEAD.format(what="heading, slope and banking channels", end_u="10.0",
                  extra=UNIFORM_V + "REFERENCE_LINE_START_X   = 2.0\n"
                  "REFERENCE_LINE_START_Y   = 1.0\nREFERENCE_LINE_START_Z   = 0.5\n",
                  fmt="LRFI",
                  channels="D:reference line phi,rad\nD:reference line slope,m/m\n"
                  "D:reference line banking,m/m\n" + zchannels(False))
      + text_rows(bank_rows, 10))

good = HEAD.format(what="bad", end_u="10.0", extra=UNIFORM_V, fmt="LRFI",
                   channels=zchannels(False))
rows = text_rows(quad_rows, 10)
write("bad_format.crg", good.replace("#:LRFI", "#:XXXX") + rows)
lines = rows.split("\n")
lines[3] = lines[3][:20] + "   abc    " + lines[3][30:]
write("bad_number.crg", good + "\n".join(lines))
write("bad_short.crg", good + "\n".join(rows.split("\n")[:15]) + "\n")
write("bad_end_u.crg", good.replace("END_U     = 10.0", "END_U     = 10.2") + rows)
write("bad_no_data.crg", good.split("$$$$")[0])
write("bad_v_count.crg", good.replace("INCREMENT = 0.5\n$!", "INCREMENT = 0.25\n$!") + rows)
write("bad_file_ref.crg", "$CT\nreference\n$ROAD_CRG_FILE\n  other.crg\n$!***\n")
allnan = [r[:] for r in quad_rows]
allnan[6] = [None] * len(V)
write("bad_all_missing.crg", good + text_rows(allnan, 10))
write("bad_channel.crg", good.replace("D:long section 1,m", "D:tyre pressure,Pa") + rows)
write("bad_extra_rows.crg", good + rows + rows.split("\n")[0] + "\n")

# a plane as a grid: z = u / 16 - v / 32 (exact in single precision on this grid)
plane_rows = [[u / 16.0 - v / 32.0 for v in V] for u in U]
flat = [x for r in plane_rows for x in r]
data = b"".join(struct.pack(">f", x) for x in flat)
data += struct.pack(">f", float("nan")) * (((-len(data)) % 80) // 4)
write("plane_krbi.crg", HEAD.format(what="a plane z = u/16 - v/32, KRBI", end_u="10.0",
                                    extra=UNIFORM_V, fmt="KRBI", channels=zchannels(False)),
      data)

# a rough road for the benchmark: u 0 ... 10 m and v -1 ... 1 m on a 5 cm grid, a 3 mm
# undulation plus 1 mm of pseudo-random texture (fixed seed), KRBI
import random
random.seed(19)
RU = [0.05 * i for i in range(201)]
RV = [-1.0 + 0.05 * j for j in range(41)]
rough = [[0.003 * math.sin(2.0 * u) * math.cos(1.5 * v) + 0.001 * (random.random() - 0.5)
          for v in RV] for u in RU]
def krbi(rows, phi):
    """The KRBI data of rows (a leading heading channel of zeros when phi), padded to 80."""
    data = b"".join(struct.pack(">f", x) for r in rows for x in ([0.0] if phi else []) + r)
    return data + struct.pack(">f", float("nan")) * (((-len(data)) % 80) // 4)


def write_with_phi(name, what, head, rows):
    """name.crg, and name_phi.crg: the same rows on a heading channel of zeros."""
    write(name + ".crg", head, krbi(rows, False))
    write(name.replace("_krbi", "_phi_krbi") + ".crg",
          head.replace(what, what + " on a heading channel of zeros")
          .replace("D:long section 1,m\n", "D:reference line phi,rad\nD:long section 1,m\n"),
          krbi(rows, True))


def head_5cm(what, end_u, v_right, v_left, nv):
    """The header of a KRBI grid of 5 cm in both directions."""
    h = HEAD.format(what=what, end_u=end_u, fmt="KRBI",
                    extra="LONG_SECTION_V_RIGHT     = %s\nLONG_SECTION_V_LEFT      = %s\n"
                          "LONG_SECTION_V_INCREMENT = 0.05\n" % (v_right, v_left),
                    channels="".join("D:long section %d,m\n" % (j + 1) for j in range(nv)))
    return h.replace("INCREMENT = 0.5\n", "INCREMENT = 0.05\n", 1).replace(
        "U:reference line u,m,0,0.5", "U:reference line u,m,0,0.05")


head = head_5cm("rough road, KRBI", "10.0", "-1.0", "1.0", 41)
# and the same rough road on a "curved" reference line: a heading channel of zeros, so the
# surface is the same but the grid takes the curved line's evaluation (nearest segment)
# and has no tile bounds -- the contact search without any height bound (rows contact
# 11.x compare the two)
write_with_phi("rough_krbi", "rough road", head, rough)

# the quadratic grid on a straight reference line with slope and banking channels (no
# heading channel): z = quad + the line's height + banking v (rows road 7.9, 8.x)
bs_rows = [[0.01 + 0.002 * i if i else None, 0.02 - 0.001 * i] + quad_rows[i]
           for i in range(len(U))]
write("bank_slope.crg",
      HEAD.format(what="quadratic grid with slope and banking channels, straight line",
                  end_u="10.0", extra=UNIFORM_V + "REFERENCE_LINE_START_Z   = 0.25\n",
                  fmt="LRFI",
                  channels="D:reference line slope,m/m\nD:reference line banking,m/m\n"
                  + zchannels(False))
      + text_rows(bs_rows, 10))

# a 2 cm step at u = 2 m on a 5 cm grid (u 0 ... 4 m, v -0.5 ... 0.5 m), and the same on
# a heading channel of zeros: where the tyre touches the edge and the flat at once, the
# search for a second contact restarts (rows contact 11.x)
SU = [0.05 * i for i in range(81)]
SV = [-0.5 + 0.05 * j for j in range(21)]
step = [[0.02 if u >= 2.0 - 1e-9 else 0.0 for v in SV] for u in SU]
write_with_phi("step_krbi", "2 cm step", head_5cm("2 cm step, KRBI", "4.0", "-0.5", "0.5", 21),
               step)
