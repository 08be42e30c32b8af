#!/usr/bin/env python3
# usage: scripts/strip_normals.py IN.glb OUT.glb  (a normal-less layout for `sinew bench load`)
# Writes a copy of a GLB without the NORMAL attribute (the accessor stays, unused).
import json, struct, sys
src, dst = sys.argv[1], sys.argv[2]
d = open(src, 'rb').read()
jl = struct.unpack('<I', d[12:16])[0]
doc = json.loads(d[20:20 + jl])
for m in doc['meshes']:
    for p in m['primitives']:
        p['attributes'].pop('NORMAL', None)
j = json.dumps(doc, separators=(',', ':')).encode()
j += b' ' * ((4 - len(j) % 4) % 4)
rest = d[20 + jl:]
out = struct.pack('<III', 0x46546C67, 2, 12 + 8 + len(j) + len(rest)) + struct.pack('<II', len(j), 0x4E4F534A) + j + rest
open(dst, 'wb').write(out)
