# Meshes that size the wasm decoder's default limits (web/README.md, "Memory"):
#   python3 web/tools/limit_meshes.py torus N OUT.ply    # N x N torus grid: V = N^2, E = 3V, T = 2V
#   python3 web/tools/limit_meshes.py cliques N OUT.ply  # N disjoint 13-vertex cliques, every triangle a face
# then encode them with the CLI (wfc encode -q 11) and decode in node, reading decoder.memoryBytes().
import sys, itertools, struct
def write_ply(path, verts, faces):
    with open(path,'wb') as f:
        f.write(f"ply\nformat binary_little_endian 1.0\nelement vertex {len(verts)}\nproperty float x\nproperty float y\nproperty float z\nelement face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
        f.write(b''.join(struct.pack('<3f',*v) for v in verts))
        f.write(b''.join(struct.pack('<B3i',3,*t) for t in faces))
kind=sys.argv[1]; n=int(sys.argv[2])
if kind=='cliques':
    import math
    verts=[];faces=[]
    for c in range(n):
        base=len(verts)
        for i in range(13):
            a=2*math.pi*i/13
            verts.append(((c%100)*3+math.cos(a),(c//100)*3+math.sin(a),(i%3)*0.3))
        for t in itertools.combinations(range(13),3):
            faces.append(tuple(base+x for x in t))
    write_ply(sys.argv[3],verts,faces)
elif kind=='torus':
    import math
    N=n;M=n
    verts=[];faces=[]
    for i in range(N):
        for j in range(M):
            u=2*math.pi*i/N;v=2*math.pi*j/M
            verts.append(((2+math.cos(v))*math.cos(u),(2+math.cos(v))*math.sin(u),math.sin(v)))
    for i in range(N):
        for j in range(M):
            a=i*M+j;b=((i+1)%N)*M+j;c=((i+1)%N)*M+(j+1)%M;d=i*M+(j+1)%M
            faces.append((a,b,c));faces.append((a,c,d))
    write_ply(sys.argv[3],verts,faces)
