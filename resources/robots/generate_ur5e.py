#!/usr/bin/env python3
"""Writes resources/robots/ur5e.urdf and the simple visual meshes in resources/models/.

Kinematics: Universal Robots' published UR5e DH parameters. Link masses and centres of mass:
Universal Robots' published UR5e dynamics table. Inertias: solid-cylinder approximations of each
link (the approach ROS-Industrial's ur_description takes), because UR does not publish them.

URDF link i frame = DH frame i-1 turned by joint i (the joint rotates about its z axis at the
link origin); joint i+1 sits at Tz(d_i) Tx(a_i) Rx(alpha_i) in it. tool0 is the flange frame (z
out of the flange). Meshes are binary STL cylinders in metres, < 1 MB each.
Pure Python, no dependencies: `python3 resources/robots/generate_ur5e.py` from the repo root.
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.join(HERE, "..", "models")

D = [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996]
A = [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0]
ALPHA = [math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0]
MASS = [3.761, 8.058, 2.846, 1.37, 1.3, 0.365]
COM_DH = [(0.0, -0.02561, 0.00193), (0.2125, 0.0, 0.11336), (0.15, 0.0, 0.0265),
          (0.0, -0.0018, 0.01634), (0.0, 0.0018, 0.01634), (0.0, 0.0, -0.001159)]
# (radius, length, axis) of the cylinder used for each link's inertia, in the URDF link frame.
CYL = [(0.06, 0.15, "z"), (0.054, 0.425, "x"), (0.04, 0.392, "x"), (0.045, 0.12, "z"),
       (0.045, 0.12, "z"), (0.045, 0.05, "z")]
NAMES = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"]
LINKS = ["shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link",
         "wrist_3_link"]
EFFORT = [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]
VELOCITY = [math.pi] * 6  # UR5e: 180 deg/s on every joint
LIMIT = [2 * math.pi, 2 * math.pi, math.pi, 2 * math.pi, 2 * math.pi, 2 * math.pi]


def rx(v, a):
    c, s = math.cos(a), math.sin(a)
    return (v[0], c * v[1] - s * v[2], s * v[1] + c * v[2])


def com_link(i):
    r = rx(COM_DH[i], ALPHA[i])
    return (A[i] + r[0], r[1], D[i] + r[2])


def cyl_inertia(m, r, h, axis):
    ia = 0.5 * m * r * r
    it = m * (3 * r * r + h * h) / 12.0
    return {"x": (ia, it, it), "y": (it, ia, it), "z": (it, it, ia)}[axis]


def f(x):
    return "%.10g" % x


def cylinder(p0, p1, r, n=32):
    """Triangles of a closed cylinder from p0 to p1."""
    ax = [p1[k] - p0[k] for k in range(3)]
    L = math.sqrt(sum(c * c for c in ax))
    w = [c / L for c in ax]
    t = (1.0, 0.0, 0.0) if abs(w[0]) < 0.9 else (0.0, 1.0, 0.0)
    u = (w[1] * t[2] - w[2] * t[1], w[2] * t[0] - w[0] * t[2], w[0] * t[1] - w[1] * t[0])
    un = math.sqrt(sum(c * c for c in u))
    u = [c / un for c in u]
    v = (w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0])
    ring = lambda p, k: tuple(p[j] + r * (math.cos(2 * math.pi * k / n) * u[j] +
                                          math.sin(2 * math.pi * k / n) * v[j]) for j in range(3))
    tris = []
    for k in range(n):
        a0, a1, b0, b1 = ring(p0, k), ring(p0, k + 1), ring(p1, k), ring(p1, k + 1)
        tris += [(a0, b0, b1), (a0, b1, a1), (tuple(p0), a1, a0), (tuple(p1), b0, b1)]
    return tris


def box(c, h):
    x0, x1 = c[0] - h[0], c[0] + h[0]
    y0, y1 = c[1] - h[1], c[1] + h[1]
    z0, z1 = c[2] - h[2], c[2] + h[2]
    P = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, c2, d in faces:
        tris += [(P[a], P[b], P[c2]), (P[a], P[c2], P[d])]
    return tris


def write_stl(name, tris):
    path = os.path.join(MODELS, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as out:
        out.write(b"teleop-console generated mesh".ljust(80, b" "))
        out.write(struct.pack("<I", len(tris)))
        for t in tris:
            e1 = [t[1][k] - t[0][k] for k in range(3)]
            e2 = [t[2][k] - t[0][k] for k in range(3)]
            nrm = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                   e1[0] * e2[1] - e1[1] * e2[0])
            ln = math.sqrt(sum(c * c for c in nrm)) or 1.0
            out.write(struct.pack("<3f", *(c / ln for c in nrm)))
            for p in t:
                out.write(struct.pack("<3f", *p))
            out.write(b"\0\0")


def meshes():
    write_stl("ur5e/base.stl", cylinder((0, 0, 0), (0, 0, 0.09), 0.075))
    write_stl("ur5e/shoulder.stl", cylinder((0, 0, 0.0), (0, 0, 0.16), 0.06) +
              cylinder((0, -0.07, 0.1625), (0, 0.07, 0.1625), 0.06))
    # upper arm: joint 2 housing at origin (axis z), tube to joint 3 at (-0.425, 0, 0)
    write_stl("ur5e/upper_arm.stl", cylinder((0, 0, -0.07), (0, 0, 0.07), 0.06) +
              cylinder((0, 0, 0.0), (-0.425, 0, 0.0), 0.045) +
              cylinder((-0.425, 0, -0.06), (-0.425, 0, 0.06), 0.05))
    write_stl("ur5e/forearm.stl", cylinder((0, 0, 0.0), (-0.3922, 0, 0.0), 0.035) +
              cylinder((-0.3922, 0, -0.05), (-0.3922, 0, 0.05), 0.045))
    write_stl("ur5e/wrist_1.stl", cylinder((0, 0, 0.0), (0, 0, 0.1333), 0.04) +
              cylinder((0, -0.05, 0.1333), (0, 0.05, 0.1333), 0.045))
    write_stl("ur5e/wrist_2.stl", cylinder((0, 0, 0.0), (0, 0, 0.0997), 0.04) +
              cylinder((0, -0.05, 0.0997), (0, 0.05, 0.0997), 0.045))
    write_stl("ur5e/wrist_3.stl", cylinder((0, 0, 0.0), (0, 0, 0.0996), 0.038))
    # chalk tool in the flange frame: holder 0.12 m, chalk 0.03 m, tip at z = 0.15 m
    write_stl("chalk_tool.stl", cylinder((0, 0, 0), (0, 0, 0.12), 0.02) +
              cylinder((0, 0, 0.12), (0, 0, 0.15), 0.0055))
    # blackboard: 1.2 m x 0.9 m x 0.02 m slab, writing face at z = 0, normal +z
    write_stl("blackboard.stl", box((0, 0, -0.01), (0.6, 0.45, 0.01)))


def urdf():
    out = ['<?xml version="1.0"?>',
           '<!-- Generated by resources/robots/generate_ur5e.py: UR5e-class arm. DH parameters',
           '     and link masses/centres of mass are Universal Robots\' published UR5e values;',
           '     inertias are solid-cylinder approximations. -->',
           '<robot name="ur5e">',
           '  <link name="base_link">',
           '    <inertial><origin xyz="0 0 0.04"/><mass value="4.0"/>',
           '      <inertia ixx="0.0061" ixy="0" ixz="0" iyy="0.0061" iyz="0" izz="0.0113"/>',
           '    </inertial>',
           '    <visual><geometry><mesh filename="../models/ur5e/base.stl"/></geometry></visual>',
           '  </link>']
    meshes_of = ["shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3"]
    for i in range(6):
        parent = "base_link" if i == 0 else LINKS[i - 1]
        if i == 0:
            xyz, rpy = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
        else:
            xyz, rpy = (A[i - 1], 0.0, D[i - 1]), (ALPHA[i - 1], 0.0, 0.0)
        c = com_link(i)
        ixx, iyy, izz = cyl_inertia(MASS[i], *CYL[i])
        out += ['  <link name="%s">' % LINKS[i],
                '    <inertial><origin xyz="%s %s %s"/><mass value="%s"/>' % (
                    f(c[0]), f(c[1]), f(c[2]), f(MASS[i])),
                '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>' % (
                    f(ixx), f(iyy), f(izz)),
                '    </inertial>',
                '    <visual><geometry><mesh filename="../models/ur5e/%s.stl"/></geometry>'
                '</visual>' % meshes_of[i],
                '  </link>',
                '  <joint name="%s_joint" type="revolute">' % NAMES[i],
                '    <parent link="%s"/><child link="%s"/>' % (parent, LINKS[i]),
                '    <origin xyz="%s %s %s" rpy="%s %s %s"/>' % tuple(f(x) for x in xyz + rpy),
                '    <axis xyz="0 0 1"/>',
                '    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>' % (
                    f(-LIMIT[i]), f(LIMIT[i]), f(EFFORT[i]), f(VELOCITY[i])),
                '  </joint>']
    out += ['  <link name="tool0"/>',
            '  <joint name="flange_joint" type="fixed">',
            '    <parent link="wrist_3_link"/><child link="tool0"/>',
            '    <origin xyz="0 0 %s" rpy="0 0 0"/>' % f(D[5]),
            '  </joint>',
            '</robot>', '']
    with open(os.path.join(HERE, "ur5e.urdf"), "w") as fh:
        fh.write("\n".join(out))


if __name__ == "__main__":
    meshes()
    urdf()
