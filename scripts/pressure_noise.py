#!/usr/bin/env python3
"""High-pass noise of a probe time series (docs/fluid.md, "Runge-Kutta option").

Usage: scripts/pressure_noise.py CSV [COLUMN] [T0 T1]
CSV: a probe file (t in column 0), e.g. DIR/probes/NAME.csv; COLUMN default 1; window T0..T1
(default 2.6..4.0 s). Prints the mean, the amplitude of the 0.05 s moving average, the RMS of the
signal minus that average ("hp") and the step-to-step RMS, resampled at 2 ms so that runs at
different dt compare on the same times.
"""
import sys, csv, math
def load(path, col=1):
    rows=[r for r in csv.reader(open(path))]
    hdr=rows[0]; data=[(float(r[0]), float(r[col])) for r in rows[1:] if len(r)>col and r[col] not in ('','nan')]
    return hdr, data
def stats(data, t0, t1, win=0.05, sample=0.002):
    # resample at `sample` (nearest at or after) so dt and dt/2 runs compare on the same times
    ts=[]; k=0; t=t0
    out=[]
    j=0
    while t<=t1+1e-9:
        while j<len(data)-1 and data[j][0] < t-1e-9: j+=1
        out.append(data[j]); t+=sample
    v=[x for _,x in out]
    h=int(round(win/2/sample))
    sm=[]
    for i in range(len(v)):
        a=max(0,i-h); b=min(len(v),i+h+1); sm.append(sum(v[a:b])/(b-a))
    inner=range(h,len(v)-h)
    hp=math.sqrt(sum((v[i]-sm[i])**2 for i in inner)/len(inner))
    amp=(max(sm[i] for i in inner)-min(sm[i] for i in inner))/2
    d=[v[i]-v[i-1] for i in range(1,len(v))]
    s2s=math.sqrt(sum(x*x for x in d)/len(d))
    mean=sum(v)/len(v)
    return dict(mean=mean, amp=amp, hp=hp, hp_rel=hp/amp if amp>0 else float('nan'), s2s=s2s, s2s_rel=s2s/amp if amp>0 else float('nan'), n=len(v))
if __name__=='__main__':
    path=sys.argv[1]; col=int(sys.argv[2]) if len(sys.argv)>2 else 1
    t0=float(sys.argv[3]) if len(sys.argv)>3 else 2.6; t1=float(sys.argv[4]) if len(sys.argv)>4 else 4.0
    hdr,data=load(path,col)
    s=stats(data,t0,t1)
    print(path, hdr[col], ' '.join(f'{k} {v:.5g}' for k,v in s.items()))
