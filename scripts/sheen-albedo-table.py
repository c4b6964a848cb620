#!/usr/bin/env python3
"""Prints the sheen albedo table of shaders/materials.glsl (mx_sheen_albedo): the directional albedo
E(n.v, r) = integral over the hemisphere of D_charlie(h) V_charlie(l, v) (n.l) dl of the
KHR_materials_sheen lobe (Charlie distribution, Estevez & Kulla 2017, and its visibility with their
lambda fit, as the Khronos Sample Viewer evaluates it), at n.v = 0.02, 1/8, ..., 1 (rows) and sheen
roughness r = 0.07 ... 1 in 8 even steps (columns). Midpoint rule, 64 x 64 samples (phi mirrored).
Python 3 standard library only:  python3 scripts/sheen-albedo-table.py
"""
import math
def helper(x,a):
    o=(1-a)**2
    A=21.5473+(25.3245-21.5473)*o; B=3.82987+(3.32435-3.82987)*o; C=0.19823+(0.16801-0.19823)*o
    D=-1.97760+(-1.27393+1.97760)*o; E_=-4.32054+(-4.85967+4.32054)*o
    return A/(1+B*x**C)+D*x+E_
def lam(c,a):
    return math.exp(helper(c,a)) if abs(c)<0.5 else math.exp(2*helper(0.5,a)-helper(1-c,a))
def E(mu, r, N=64):
    a=r*r; inv=1.0/a; s=0.0
    v=(math.sqrt(1-mu*mu),0,mu)
    dth=math.pi/2/N; dph=math.pi/N  # phi in [0, pi], doubled by symmetry
    lv=lam(mu,a)
    for i in range(N):
        t=(i+0.5)*dth; st=math.sin(t); ct=math.cos(t)
        ll=lam(ct,a)
        V=min(max(1/((1+lv+ll)*(4*mu*ct)),0),1)
        for j in range(N):
            p=(j+0.5)*dph
            hx=st*math.cos(p)+v[0]; hy=st*math.sin(p); hz=ct+mu
            ndh=hz/math.sqrt(hx*hx+hy*hy+hz*hz)
            D=(2+inv)*max(1-ndh*ndh,0)**(0.5*inv)/(2*math.pi)
            s+=D*V*ct*st
    return 2*s*dth*dph
mus = [i / 8 for i in range(9)]; mus[0]=0.02
rs=[0.07+(1-0.07)*j/7 for j in range(8)]
for m in mus:
    print("    " + ", ".join("%.4f"%E(m,r) for r in rs) + ",  // n.v %.3f"%m)

