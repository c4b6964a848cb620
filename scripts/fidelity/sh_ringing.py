"""Diffuse irradiance of an HDR: 9 spherical-harmonic coefficients (as flythrough projects them, from
a box-filtered 128 x 64 copy) against the brute-force cosine integral, for a few normals.

Run by hand with the fidelity venv's Python (it reads the HDR through bpy):

  python scripts/fidelity/sh_ringing.py ../shared/environments/qwantani_afternoon_puresky_1k.hdr

A small, very bright sun rings in 9 coefficients: facing away from it the SH irradiance loses
its red and green (clamped at 0 in shaders/environment.glsl), so those surfaces draw dark blue.
"""
import math
import sys

import bpy
import numpy as np

im=bpy.data.images.load(sys.argv[1])
w,h=im.size; p=np.array(im.pixels[:],dtype=np.float64).reshape(h,w,4)[::-1,:,:3]
# box-filter to 128x64 like ours
p=p.reshape(64,h//64,128,w//128,3).mean((1,3)); h,w=64,128
v=(np.arange(h)+0.5)/h; u=(np.arange(w)+0.5)/w
th=v*math.pi; ph=(u-0.5)*2*math.pi
TH,PH=np.meshgrid(th,ph,indexing='ij')
x=np.sin(TH)*np.cos(PH); y=np.cos(TH); z=np.sin(TH)*np.sin(PH)
dw=(2*math.pi/w)*(math.pi/h)*np.sin(TH)
Y=[0.282095*np.ones_like(x),0.488603*y,0.488603*z,0.488603*x,1.092548*x*y,1.092548*y*z,0.315392*(3*z*z-1),1.092548*x*z,0.546274*(x*x-y*y)]
L=[(p*(b*dw)[...,None]).sum((0,1)) for b in Y]
A=[math.pi]+[2*math.pi/3]*3+[math.pi/4]*5
def sh_E(n):
    nx,ny,nz=n
    Yn=[0.282095,0.488603*ny,0.488603*nz,0.488603*nx,1.092548*nx*ny,1.092548*ny*nz,0.315392*(3*nz*nz-1),1.092548*nx*nz,0.546274*(nx*nx-ny*ny)]
    return sum(A[i]*L[i]*Yn[i] for i in range(9))
def true_E(n):
    c=np.clip(x*n[0]+y*n[1]+z*n[2],0,None)
    return (p*(c*dw)[...,None]).sum((0,1))
for name,n in [('-Z',(0,0,-1)),('+Z',(0,0,1)),('up',(0,1,0)),('-X',(-1,0,0)),('sun',(0.61,0.66,0.44)),('120 deg from sun, horizontal', None)]:
    if n is None:
        s=np.array([0.61,0.0,0.44]); s/=np.linalg.norm(s); n=(-s[0]*0.5+ s[2]*0.866, 0, -s[2]*0.5 - s[0]*0.866)
    n=np.array(n)/np.linalg.norm(n)
    print(f"{name:34s} SH9 E/pi {np.round(sh_E(n)/math.pi,3)}  true E/pi {np.round(true_E(n)/math.pi,3)}")
