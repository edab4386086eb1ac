#!/usr/bin/env python3
"""image_check.py FILE [COLOUR ...]: FILE (.png or .svg) is a real, non-blank
image.  A PNG: its chunks and CRCs, an 8-bit RGB(A) IHDR of at least
1200 x 700, pixel data that inflates to exactly the rows the IHDR says and
is not blank (at least 6 distinct colours); with COLOURs its rows are
unfiltered (the five PNG filters; slow in Python, some seconds an image)
and each COLOUR (#rrggbb) must be a pixel's, within 40 in each channel,
else the distinct bytes of the filtered rows stand for the colours.  An
SVG: XML with an <svg> root at least 1200 x 700 (width and height, or its
viewBox), drawing at least 20 elements in at least 3 distinct colours,
each COLOUR used as a stroke or fill.  Independent of dps and gnuplot: the
standard library only.  Exit 0 when it is, 1 (with the reason) when not."""
import re
import struct
import sys
import xml.etree.ElementTree as ET
import zlib


def fail(msg):
    print("FAIL: %s: %s" % (sys.argv[1], msg))
    sys.exit(1)


def png_pixels(data, decode):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("no PNG signature")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]
        if zlib.crc32(kind + body) & 0xffffffff != crc:
            fail("bad CRC in chunk %r" % kind)
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
        pos += 12 + n
    if not ihdr:
        fail("no IHDR")
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        fail("not 8-bit RGB(A), not interlaced (depth %d, colour type %d)" % (depth, ctype))
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = w * bpp
    if len(raw) != h * (stride + 1):
        fail("pixel data of %d bytes for %d x %d" % (len(raw), w, h))
    if not decode:
        # the colours of a plot on white show as distinct filtered bytes
        # too: a blank image (all one colour) filters to a handful
        return w, h, set(bytes([b]) * 3 for b in set(raw[k] for k in range(0, len(raw), 7)))
    prev = bytearray(stride)
    colours = set()
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif f != 0:
                fail("filter %d on row %d" % (f, y))
        for x in range(0, stride, bpp):
            colours.add(bytes(line[x:x + 3]))
        prev = line
    return w, h, colours


def near(c, want):
    return all(abs(c[k] - want[k]) <= 40 for k in range(3))


def main():
    path, wanted = sys.argv[1], [bytes.fromhex(c.lstrip("#")) for c in sys.argv[2:]]
    data = open(path, "rb").read()
    if path.endswith(".png"):
        w, h, colours = png_pixels(data, bool(wanted))
        if w < 1200 or h < 700:
            fail("%d x %d, smaller than 1200 x 700" % (w, h))
        if len(colours) < 6:
            fail("%d distinct colours (or filtered bytes): blank or nearly" % len(colours))
        for want in wanted:
            if not any(near(c, want) for c in colours):
                fail("no colour near #%s" % want.hex())
        print("ok: %s: PNG %d x %d, %d %s" % (path, w, h, len(colours),
                                              "colours" if wanted else "distinct filtered bytes"))
        return
    try:
        root = ET.fromstring(data)
    except ET.ParseError as e:
        fail("not XML: %s" % e)
    if not root.tag.endswith("svg"):
        fail("the root is <%s>, not <svg>" % root.tag)
    box = root.get("viewBox", "0 0 0 0").split()
    size = [float(re.match(r"[0-9.]*", root.get(k, box[2 + i])).group(0) or 0)
            for i, k in enumerate(("width", "height"))]
    if size[0] < 1200 or size[1] < 700:
        fail("%g x %g, smaller than 1200 x 700" % tuple(size))
    elements, colours = 0, set()
    for e in root.iter():
        tag = e.tag.split("}")[-1]
        if tag in ("path", "polyline", "line", "rect", "circle", "use", "text", "polygon"):
            elements += 1
        text = " ".join(v for k, v in e.attrib.items() if k in ("stroke", "fill", "style", "color"))
        for m in re.finditer(r"#([0-9a-fA-F]{6})\b|rgb\(\s*(\d+),\s*(\d+),\s*(\d+)\s*\)|\b(black|white)\b", text):
            if m.group(5):
                colours.add(b"\0\0\0" if m.group(5) == "black" else b"\xff\xff\xff")
            else:
                colours.add(bytes.fromhex(m.group(1)) if m.group(1)
                            else bytes(int(m.group(k)) for k in (2, 3, 4)))
    if elements < 20:
        fail("%d drawn elements: blank or nearly" % elements)
    if len(colours) < 3:
        fail("%d distinct colours" % len(colours))
    for want in wanted:
        if not any(near(c, want) for c in colours):
            fail("no colour near #%s" % want.hex())
    print("ok: %s: SVG %g x %g, %d elements, %d colours" % (path, size[0], size[1], elements, len(colours)))


main()
