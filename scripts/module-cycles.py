# Module import cycles in each crate: pairs of modules (neither inside the other) that use
# each other through `crate::` or `super::` paths, comments and tests left out.
#   python3 scripts/module-cycles.py   (prints nothing when there are none)
import os,re,sys,itertools
import pathlib
root=str(pathlib.Path(__file__).resolve().parent.parent)
for crate in ['argus-core','argus-3d','argus-mtsp','argus-sim','argus-viewer']:
    src=os.path.join(root,crate,'src')
    mods={}
    for dp,dn,fn in os.walk(src):
        for f in fn:
            if not f.endswith('.rs'): continue
            p=os.path.relpath(os.path.join(dp,f),src)[:-3].split('/')
            if p[-1]=='mod': p=p[:-1]
            if p in (['lib'],['main']): p=[]
            mods[tuple(p)]=open(os.path.join(dp,f)).read()
    known=set(mods)
    def resolve(path):
        best=()
        for i in range(len(path),0,-1):
            if tuple(path[:i]) in known: return tuple(path[:i])
        return ()
    edges=set()
    for m,txt in mods.items():
        # strip tests module
        txt=re.split(r'#\[cfg\(test\)\]\s*mod tests',txt)[0]
        txt="\n".join(l for l in txt.split("\n") if not l.strip().startswith("//"))
        for mm in re.finditer(r'crate::((?:\w+::)*\w+)',txt):
            t=resolve(mm.group(1).split('::'))
            if t and t!=m: edges.add((m,t))
        for mm in re.finditer(r'\bsuper::((?:\w+::)*\w+)',txt):
            base=list(m[:-1])
            t=resolve(base+mm.group(1).split('::'))
            if t and t!=m: edges.add((m,t))
        # use super::{a, b}
        for mm in re.finditer(r'use super::\{([^}]*)\}',txt):
            for name in re.findall(r'\w+',mm.group(1)):
                t=resolve(list(m[:-1])+[name])
                if t and t!=m: edges.add((m,t))
        for mm in re.finditer(r'use crate::\{([^}]*)\}',txt):
            for name in re.findall(r'(\w+)::',mm.group(1)):
                t=resolve([name])
                if t and t!=m: edges.add((m,t))
    anc=lambda a,b: a[:len(b)]==b or b[:len(a)]==a
    for a,b in sorted(edges):
        if (b,a) in edges and a<b and not anc(a,b):
            print(crate, '::'.join(a), '<->', '::'.join(b))
