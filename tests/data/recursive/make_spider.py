import sys
legs = int(sys.argv[1]) if len(sys.argv) > 1 else 4
per = int(sys.argv[2]) if len(sys.argv) > 2 else 9
kinds = ["rot_z", "rot_x", "rot_y", "rot_y", "trans_x", "rot_y", "rot_x", "rot_z", "rot_y", "rot_x", "rot_z"]
out = []
w = out.append
w("format: hybridyn-model 1")
w(f"name: spider{legs}x{per}")
w("parameters:\n  g: 9.81\n  m: 1.5")
w("gravity: [0.3, -0.4, -g]")
w("coordinates:")
trunk = ["rot_z", "rot_y", "trans_z", "rot_x"]
for i, k in enumerate(trunk):
    w(f"  - {{name: t{i}, unit: {'m' if k.startswith('trans') else 'rad'}, reference: {0.1*(i+1)}}}")
for l in range(legs):
    for j in range(per):
        k = kinds[j % len(kinds)]
        w(f"  - {{name: l{l}_{j}, unit: {'m' if k.startswith('trans') else 'rad'}, reference: {0.05*(j+1) - 0.1*l}}}")
w("frames:")
parent = "world"
for i, k in enumerate(trunk):
    w(f"  - {{name: T{i}, parent: {parent}, transforms: [{{trans_x: 0.05}}, {{{k}: t{i}}}]}}")
    parent = f"T{i}"
for l in range(legs):
    p = parent
    for j in range(per):
        k = kinds[j % len(kinds)]
        pre = f"{{rot_z: {l}*pi/2}}, {{trans_x: 0.2}}, " if j == 0 else ("{trans_z: -0.25}, " if j % 3 == 0 else "")
        w(f"  - {{name: L{l}_{j}, parent: {p}, transforms: [{pre}{{{k}: l{l}_{j}}}]}}")
        p = f"L{l}_{j}"
w("bodies:")
for i in range(len(trunk)):
    w(f"  - {{name: bT{i}, frame: T{i}, mass: m, com: [0.01, 0.02, 0.03], inertia: {{diag: [0.01, 0.02, 0.025]}}}}")
for l in range(legs):
    for j in range(per):
        w(f"  - {{name: bL{l}_{j}, frame: L{l}_{j}, mass: {0.3 + 0.1*j}, com: [0.02, -0.01, -0.1], inertia: {{diag: [0.003, 0.004, 0.002]}}}}")
w("constraints: []")
n = len(trunk) + legs*per
nP = sum(1 for k in trunk if k.startswith('trans')) + sum(1 for l in range(legs) for j in range(per) if kinds[j % len(kinds)].startswith('trans'))
w(f"mobility: {{space: 6, links: {n+1}, joints: {{R: {n-nP}, P: {nP}}}}}")
print("\n".join(out))
