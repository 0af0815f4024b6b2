#!/bin/bash
# Re-verifies the numbered cases of issue 12 against a built trazo binary (default
# target/debug/trazo; TRAZO=path to choose): each under `prlimit --as=4G` and `timeout 60`, printing
# the exit code, seconds, size of standard error, files left behind and the last line of the
# message. Large inputs are generated once under $WORK (default /tmp/trazo-hostile).
ROOT=$(cd "$(dirname "$0")/.." && pwd)
T=${TRAZO:-$ROOT/target/debug/trazo}
FX=$ROOT/fixtures
W=${WORK:-/tmp/trazo-hostile}/w; rm -rf $W; mkdir -p $W
GEN=${WORK:-/tmp/trazo-hostile}/gen; mkdir -p $GEN
py() { GEN=$GEN python3 - "$@"; }
# generators (once)
[ -f $GEN/same50k.stl ] || py <<'P'
import struct, os
GEN = os.environ['GEN']
def stl(path,n):
    rec=struct.pack('<12f',0,0,1, 0,0,0, 10,0,0, 0,10,0)+b'\0\0'
    open(path,'wb').write(b'\0'*80+struct.pack('<I',n)+rec*n)
for n,name in [(50000,'same50k'),(30000,'same30k'),(1000000,'same1m'),(2000,'same2k'),(0,'none')]:
    stl(GEN+f'/{name}.stl',n)
n=40000
with open(GEN+'/stack40k.geo','w') as f:
    f.write(f"{4*n} {n} {5*n}\n")
    for z in range(n):
        for x,y in [(0,0),(1,0),(1,1),(0,1)]: f.write(f"{x} {y} {z}\n")
    for k in range(n):
        b=4*k+1; f.write(f"4 {b} {b+1} {b+2} {b+3}\n")
import math
n=65536
with open(GEN+'/disc.geo','w') as f:
    f.write(f"{n} 1 {n+1}\n")
    for k in range(n):
        a=k/n*2*math.pi; f.write(f"{math.cos(a):.9f} {math.sin(a):.9f} 0\n")
    f.write(str(n)+''.join(f" {k}" for k in range(1,n+1))+"\n")
# 300x300 grid OBJ far from origin
with open(GEN+'/grid300.obj','w') as f:
    N=300
    for j in range(N+1):
        for i in range(N+1): f.write(f"v {1e6+i*0.01} {1e6+j*0.01} {math.sin(i*0.1)*0.01}\n")
    for j in range(N):
        for i in range(N):
            a=j*(N+1)+i+1; f.write(f"f {a} {a+1} {a+N+2} {a+N+1}\n")
open(GEN+'/token50m.geo','w').write('7'*(50<<20)+" 1 3\n")
for ext,pre in [('obj','v '),('stl','solid x\nfacet normal '),('json','{"models": ['),('dat','')]:
    open(GEN+f'/token50m.{ext}','w').write(pre+'7'*(50<<20)+"\n")
P
[ -f $GEN/token1g.geo ] || { truncate -s 1G $GEN/token1g.geo; }
[ -f $GEN/sparse2g.dat ] || truncate -s 2G $GEN/sparse2g.dat
[ -f $GEN/nul2g.svg ] || truncate -s 2G $GEN/nul2g.svg

N=0
case_() { # name expect -- args...   (runs in a fresh dir $D; inputs may be prepared in $D before)
  local name=$1 expect=$2; shift 2
  local before; before=$(ls -A "$D" | sort)
  local t0=$(date +%s.%N)
  ( cd "$D" && timeout 60 prlimit --as=4000000000 -- "$@" >"$W/$name.out" 2>"$W/$name.err" )
  local rc=$? t1=$(date +%s.%N)
  local after; after=$(ls -A "$D" | sort)
  local left; left=$(comm -13 <(echo "$before") <(echo "$after") | tr '\n' ' ')
  local last; last=$(tail -c 2000 "$W/$name.err" | tail -n1 | cut -c1-160)
  local elen; elen=$(wc -c < "$W/$name.err")
  printf '%-34s exp=%-4s rc=%-3s %6.2fs err=%sB left=[%s] | %s\n' "$name" "$expect" "$rc" "$(echo "$t1-$t0"|bc)" "$elen" "$left" "$last"
}
newdir() { D=$W/d$((N++)); mkdir -p $D; }

# 1. hidden-line index memory/time
newdir; ln -s $GEN/same50k.stl $D/s.stl; case_ 1.same50k 0 $T render s.stl -o out.svg
newdir; ln -s $GEN/same30k.stl $D/s.stl; case_ 1.same30k 0 $T render s.stl -o out.svg
newdir; ln -s $GEN/stack40k.geo $D/s.geo; case_ 1.stack40k-top 0 $T render s.geo --view top -o out.svg
grep -c '<path\|<polyline' $D/out.svg 2>/dev/null | sed 's/^/    paths in stack40k: /'
newdir; ln -s $GEN/disc.geo $D/s.geo; case_ 1.disc65536 0 $T render s.geo --view front -o out.svg
newdir; ln -s $GEN/same1m.stl $D/s.stl; case_ 1.same1m 0 $T render s.stl -o out.svg
# 2. sizes
newdir; case_ 2.table-samples-1e9 1 $T table x --samples 1000000000
newdir; case_ 2.isosamples-1e5 1 $T splot 'x*y' --isosamples 100000 -o s.svg
newdir; case_ 2.isosamples-1e5x1e5-h3d 1 $T splot 'x*y' --isosamples 100000,100000 --hidden3d -o s.svg
newdir; case_ 2.isosamples-3000-h3d 1 $T splot 'x*y' --isosamples 3000 --hidden3d -o s.svg
# 3. side inputs
newdir; case_ 3.splot-data-zero 1 $T splot --data /dev/zero -o s.svg
newdir; case_ 3.lighting-zero 1 $T render $FX/cube.geo --lighting /dev/zero -o c.svg
newdir; case_ 3.device-zero 1 $T render $FX/cube.geo --device d@/dev/zero -o c.hpgl
newdir; ln -s /dev/zero $D/z.svg; case_ 3.stats-symlink-zero 1 $T stats z.svg
newdir; ln -s $GEN/sparse2g.dat $D/s.dat; case_ 3.splot-data-sparse2g 1 $T splot --data s.dat -o s.svg
newdir; ln -s $GEN/nul2g.svg $D/n.svg; case_ 3.stats-nul2g-svg 1 $T stats n.svg
# 4. huge tokens
newdir; ln -s $GEN/token1g.geo $D/t.geo; case_ 4.token-1g-geo 1 $T render t.geo -o o.svg
for e in geo obj stl json; do newdir; ln -s $GEN/token50m.$e $D/t.$e; case_ 4.token-50m-$e 1 $T render t.$e -o o.svg; done
newdir; ln -s $GEN/token50m.dat $D/t.dat; case_ 4.token-50m-data 1 $T splot --data t.dat -o o.svg
# 5. time
newdir; ln -s $GEN/grid300.obj $D/g.obj; case_ 5.weld-1e-16-far 0 $T render g.obj --weld 1e-16 -o o.svg
newdir; ln -s $GEN/same2k.stl $D/s.stl; case_ 5.intersections-2k 0 $T render s.stl --intersections -o o.svg
# 6. output failures
newdir; $T render $FX/cube.geo -o $D/c.svg; D2=$D
newdir; cp $D2/c.svg $D/; ( cd $D; timeout 20 $T stats c.svg > /dev/full 2>$W/6a.err; echo "6.stats>/dev/full rc=$? | $(tail -n1 $W/6a.err)" )
( cd $D; timeout 20 $T render $FX/house.geo --dump-scene > /dev/full 2>$W/6b.err; echo "6.dump-scene>/dev/full rc=$? | $(tail -n1 $W/6b.err)" )
( cd $D; timeout 20 $T table x --samples 200000 2>$W/6c.err | head -1 >/dev/null; echo "6.table|head rc=${PIPESTATUS[0]} err=$(wc -c <$W/6c.err)B" )
newdir; case_ 6.rayon3000 0 env RAYON_NUM_THREADS=3000 $T render $FX/cube.geo -o c.svg
# 7. temp files
newdir; ( cd $D; $T render $FX/teapot.obj --fill '#c0c0c0' -o out.png --dpi 1000 2>/dev/null & p=$!; sleep 1.5; kill -TERM $p; wait $p; echo "7.kill-render rc=$? left=[$(ls -A | tr '\n' ' ')]" )
newdir; ( cd $D; sh -c "ulimit -f 1; exec $T render $FX/teapot.obj -o out.svg" 2>$W/7b.err; echo "7.ulimit-f1 rc=$? left=[$(ls -A | tr '\n' ' ')] | $(tail -n1 $W/7b.err)" )
# 8. silently wrong
newdir; printf '\xef\xbb\xbfv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n' > $D/b.obj; printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n' > $D/p.obj
case_ 8.bom-obj 0 $T render b.obj -o b.svg; $T render $D/p.obj -o $D/p.svg; cmp -s $D/b.svg $D/p.svg && echo "    bom same as plain" || echo "    BOM DIFFERS"
newdir; cp $D2/c.svg $D/; case_ 8.pen-lift-1e308 1 $T stats c.svg --pen-lift-time 1e308
newdir; ln -s $GEN/none.stl $D/n.stl; case_ 8.zero-tri-stl warn $T render n.stl -o a.svg
case_ 8.zero-tri-stl-strict 1 $T render n.stl --strict -o a2.svg
newdir; printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n' > $D/f.obj; case_ 8.skipdeg-all warn $T render f.obj --skip-degenerate -o b.svg
case_ 8.skipdeg-all-strict 1 $T render f.obj --skip-degenerate --strict -o b2.svg
newdir; case_ 8.weld-1e308 warn $T render $FX/house.geo --weld 1e308 -o c.svg
case_ 8.weld-1e308-strict 1 $T render $FX/house.geo --weld 1e308 --strict -o c2.svg
newdir; case_ 8.precision-12 1 $T render $FX/cube.geo --precision 12 -o c.svg
newdir; case_ 8.weld-3.5-house note $T render $FX/house.geo --weld 3.5 -o c.svg
case_ 8.weld-3.5-house-strict 1 $T render $FX/house.geo --weld 3.5 --strict -o c2.svg
grep -c '<path\|<polyline' $D/c.svg | sed 's/^/    paths: /'
newdir; case_ 8.weld-3.5-house-sheet note $T sheet $FX/house.geo --weld 3.5 -o c.svg
# 9. cull open models
newdir; printf '4 1 5\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 1 2 3 4\n' > $D/one.geo; case_ 9.cull-open 0 $T render one.geo --cull -o o.svg
grep -c '<path\|<polyline' $D/o.svg | sed 's/^/    paths: /'
# 10. flags
newdir; $T render $FX/cube.geo --dump-scene > $D/scene.json; case_ 10.scene-flags 1 $T render scene.json --view top --hidden dashed --rotate-x 30 --page A3 -o s.svg
# 11. errors
newdir; printf 'v 0 0 0 # c\nv 1 0 0\nv 0 1 0\nf 1 2 3 # c\n' > $D/c.obj; case_ 11.obj-trailing-comment 0 $T render c.obj -o c.svg
printf 'v 0 0 0\nv 1 0 x\nv 0 1 0\nf 1 2 3\n' > $D/bad.obj; case_ 11.obj-bad-number 1 $T render bad.obj -o c.svg
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' > $D/bad2.obj; case_ 11.obj-bad-index 1 $T render bad2.obj -o c.svg
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n' > $D/bad3.obj; case_ 11.obj-short-face 1 $T render bad3.obj -o c.svg
printf 'v 0 0 0\nvt 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/9 3\n' > $D/bad4.obj; case_ 11.obj-bad-vt 1 $T render bad4.obj -o c.svg
newdir; printf '4 1 5\n0 0 0\n1 1 0\n1 0 0\n0 1 0\n4 1 2 3 4\n' > $D/bow.geo; case_ 11.self-intersecting-quad 1 $T render bow.geo -o o.svg
newdir; printf '\xef\xbb\xbf3 1 4\n0 0 0\n1 0 0\n0 1 0\n3 1 2 3\n' > $D/b.geo; case_ 11.bom-geo 0 $T render b.geo -o o.svg
newdir; printf '{"models":[{"file":"%s"}],"camera":{"reference":[0,0,0],"normal":[1,1,1],"distance":1e400,"up":[0,0,1]}}\n' "$FX/cube.geo" > $D/s.json; case_ 11.scene-overflow 1 $T render s.json -o o.svg
newdir; case_ 11.output-error-names-o 1 $T render $FX/cube.geo -o /proc/nonexist/o.svg
newdir; case_ 11.splot-xrange 0 $T splot 'x*y' --xrange '[-1:3]' -o s.svg
# 12. README contour
newdir; case_ 12.contour-hpgl 0 $T splot 'sin(x)*cos(y)' --view 70,45 --hidden3d --contour both --levels auto:8 -o s.hpgl
