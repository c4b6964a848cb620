"""Diffuse irradiance of an HDR as flythrough computes it (an equirectangular irradiance map, the
exact cosine convolution of a box-filtered 128 x 64 copy, rows from pole to pole, read bilinearly) and as the 9 spherical-
harmonic coefficients it used before, against the brute-force cosine integral, for a few normals
and over a sphere of normals.

Run by hand with the fidelity venv's Python (it reads the HDR through bpy):

  python scripts/fidelity/irradiance_error.py ../shared/environments/qwantani_afternoon_puresky_1k.hdr

A small, very bright sun rings in 9 coefficients: facing away from it the SH irradiance loses
its red and green (clamped at 0), so those surfaces drew dark blue. The map does not ring.
"""
import math
import sys

import bpy
import numpy as np

im=bpy.data.images.load(sys.argv[1])
w,h=im.size; p=np.array(im.pixels[:],dtype=np.float64).reshape(h,w,4)[::-1,:,:3]
# box-filter to 128x64 like ours
p=p.reshape(64,h//64,128,w//128,3).mean((1,3)); h,w=64,128
def grid(w,h):
    v=(np.arange(h)+0.5)/h; u=(np.arange(w)+0.5)/w
    TH,PH=np.meshgrid(v*math.pi,(u-0.5)*2*math.pi,indexing='ij')
    return np.stack([np.sin(TH)*np.cos(PH),np.cos(TH),np.sin(TH)*np.sin(PH)],-1)
D=grid(w,h); x,y,z=D[...,0],D[...,1],D[...,2]
t=np.arange(h+1)*math.pi/h
dw=np.broadcast_to(((2*math.pi/w)*(np.cos(t[:-1])-np.cos(t[1:])))[:,None],(h,w))  # exact solid angles
flux=(p*dw[...,None]).reshape(-1,3); dirs=D.reshape(-1,3)
def true_E(n):
    return (flux*np.clip(dirs@n,0,None)[:,None]).sum(0)
Y=[0.282095*np.ones_like(x),0.488603*y,0.488603*z,0.488603*x,1.092548*x*y,1.092548*y*z,0.315392*(3*z*z-1),1.092548*x*z,0.546274*(x*x-y*y)]
L=[(p*(b*dw)[...,None]).sum((0,1)) for b in Y]
A=[math.pi]+[2*math.pi/3]*3+[math.pi/4]*5
def sh_E(n):
    nx,ny,nz=n
    Yn=[0.282095,0.488603*ny,0.488603*nz,0.488603*nx,1.092548*nx*ny,1.092548*ny*nz,0.315392*(3*nz*nz-1),1.092548*nx*nz,0.546274*(nx*nx-ny*ny)]
    return np.maximum(sum(A[i]*L[i]*Yn[i] for i in range(9)),0)
def make_map(mw):  # rows from pole to pole: theta = pi j / (rows - 1), columns at texel centers
    mh=mw//2+1; u=(np.arange(mw)+0.5)/mw; TH,PH=np.meshgrid(np.arange(mh)/(mh-1)*math.pi,(u-0.5)*2*math.pi,indexing='ij')
    N=np.stack([np.sin(TH)*np.cos(PH),np.cos(TH),np.sin(TH)*np.sin(PH)],-1).reshape(-1,3)
    return (np.clip(N@dirs.T,0,None)@flux).reshape(mh,mw,3)
def sample(m,n):  # bilinear, u wraps, rows at v = j / (rows - 1) (evaluate_irradiance)
    mh,mw=m.shape[:2]
    u=0.5+math.atan2(n[2],n[0])/(2*math.pi); v=math.acos(max(-1,min(1,n[1])))/math.pi
    fx=u*mw-0.5; fy=min(max(v*(mh-1),0),mh-1)
    x0=math.floor(fx); y0=math.floor(fy); tx=fx-x0; ty=fy-y0
    x0%=mw; x1=(x0+1)%mw; y1=min(y0+1,mh-1)
    return (m[y0,x0]*(1-tx)+m[y0,x1]*tx)*(1-ty)+(m[y1,x0]*(1-tx)+m[y1,x1]*tx)*ty
maps={mw:make_map(mw) for mw in (32,64)}
s=np.array([0.61,0.0,0.44]); s/=np.linalg.norm(s)
for name,n in [('-Z',(0,0,-1)),('+Z',(0,0,1)),('up',(0,1,0)),('-X',(-1,0,0)),('sun',(0.61,0.66,0.44)),
               ('120 deg from sun, horizontal',(-s[0]*0.5+s[2]*0.866,0,-s[2]*0.5-s[0]*0.866))]:
    n=np.array(n)/np.linalg.norm(n)
    print(f"{name:30s} E/pi  SH9 {np.round(sh_E(n)/math.pi,3)}  map64 {np.round(sample(maps[64],n)/math.pi,3)}"
          f"  exact {np.round(true_E(n)/math.pi,3)}")
# the worst error over 2000 normals, relative to E(sun side), per method
k=np.arange(2000)+0.5; yy=1-2*k/2000; rr=np.sqrt(1-yy*yy); ph=k*2.39996323
normals=np.stack([rr*np.cos(ph),yy,rr*np.sin(ph)],-1)
exact=np.array([true_E(n) for n in normals]); scale=exact.max()
for label,f in [('SH9',sh_E)]+[(f'map{mw}',lambda n,m=maps[mw]:sample(m,n)) for mw in maps]:
    err=np.abs(np.array([f(n) for n in normals])-exact)
    print(f"{label:6s} worst |E - exact| / max E: {err.max()/scale:.4f}; worst relative to exact E (rgb max): {(err/np.maximum(exact,1e-9)).max(0).round(3)}")
