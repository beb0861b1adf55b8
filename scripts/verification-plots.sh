#!/usr/bin/env bash
# Plots of docs/verification.md: the KB steady state against steady-state
# time histories (`ssi verify`) across Omega, for alpha in {1, 0.1, 0},
# tall (h-ratio 4) and short (h-ratio 1) structures on stiff (chi 100) and
# soft (chi 5) soil; paper variant, defaults otherwise.
#
# Usage: scripts/verification-plots.sh [SSI] [H]     (SSI default: build/ssi
# of this repository)
#
# With H (>= 2), the harmonic-balance overlays instead (`ssi verify
# --harmonics H`, docs/harmonic-balance.md): docs/img/verification-hb<H>-...
# .csv and .png, left panel KB as thin lines, HB(H) as dashed lines and the
# time history as points; right panel the errors of KB (solid) and of
# HB (dashed) against the time history.
#
# Writes, per case, docs/img/verification-a<alpha>-<tall|short>-<stiff|soft>
# .csv (the `ssi verify` CSV) and .png (gnuplot, pngcairo 900x500): left
# panel A1..A4, KB as lines and the time history as points; right panel
# |err| = |X_kb - X_th| / X_th of A1..A4 on a log scale.  The grid is
# 0.2:2.4:45 (step 0.05, so it contains every Omega of the doc's tables).
# The cases run SSI_JOBS at a time (default: the number of processors).
# Nothing in docs/img is touched unless every case and plot succeeds.
set -euo pipefail

# SSI relative to the caller's directory; the default relative to the repo.
ssi=${1:-}
H=${2:-}
case $ssi in
  '' | /*) ;;
  *) ssi=$(pwd)/$ssi ;;
esac
cd "$(dirname "$0")/.."
ssi=${ssi:-$(pwd)/build/ssi}
if [ ! -x "$ssi" ]; then
  echo "verification-plots: '$ssi' is not an executable ssi binary" >&2
  exit 2
fi
command -v gnuplot >/dev/null || {
  echo "verification-plots: gnuplot not found" >&2
  exit 2
}

grid=0.2:2.4:45
hbopt=()
prefix=verification
if [ -n "$H" ]; then
  hbopt=(--harmonics "$H")
  prefix=verification-hb$H
fi
jobs=${SSI_JOBS:-$(nproc 2>/dev/null || echo 2)}
outdir=docs/img
tmp=$(mktemp -d "${TMPDIR:-/tmp}/verification-plots.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# case list: alpha h-ratio chi name label
cases=()
for a in 1 0.1 0; do
  for s in "4 tall" "1 short"; do
    for soil in "100 stiff" "5 soft"; do
      read -r h struct <<<"$s"
      read -r chi soilname <<<"$soil"
      cases+=("$a $h $chi $prefix-a$a-$struct-$soilname $struct (h-ratio $h), $soilname soil (χ = $chi)")
    done
  done
done

# 1. the time histories (the slow part)
pids=()
running=0
for c in "${cases[@]}"; do
  read -r a h chi name _ <<<"$c"
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
  "$ssi" verify --alpha "$a" --h-ratio "$h" --chi "$chi" --grid "$grid" \
    "${hbopt[@]}" --output "$tmp/$name.csv" &
  pids+=($!)
  running=$((running + 1))
done
for p in "${pids[@]}"; do
  wait "$p"
done
for c in "${cases[@]}"; do
  read -r a h chi name _ <<<"$c"
  bad=$(awk -F, 'NR > 1 && $NF != "ok"' "$tmp/$name.csv" | wc -l)
  if [ "$bad" -ne 0 ]; then
    echo "verification-plots: $name: $bad point(s) without status ok" >&2
    exit 3
  fi
done

# 2. the plots
cat >"$tmp/plot.gp" <<'EOF'
# gnuplot -e "csv='...'; png='...'; ttl='...'" plot.gp
set encoding utf8
set datafile separator ","
set terminal pngcairo size 900,500 enhanced font "Sans,10"
set output png
c1 = "#1f77b4"; c2 = "#d62728"; c3 = "#2ca02c"; c4 = "#9467bd"
set multiplot layout 1,2 title ttl font "Sans,12"
set xrange [0.2:2.4]
set xtics 0.4
set mxtics 2
set grid xtics ytics
set xlabel "Ω = ω/ω_x"

set ylabel "first-harmonic amplitude"
set yrange [0:*]
set key top right box opaque samplen 2 spacing 1.1 font "Sans,9"
set label 1 "lines: KB\npoints: time history" at graph 0.97, graph 0.60 \
    right font "Sans,9"
plot csv every ::1 using 1:2 with lines lw 2 lc rgb c1 title "A1 (Γ_x)", \
     ''  every ::1 using 1:3 with points pt 7 ps 0.7 lc rgb c1 notitle, \
     ''  every ::1 using 1:5 with lines lw 2 lc rgb c2 title "A2 (Γ_θ)", \
     ''  every ::1 using 1:6 with points pt 5 ps 0.6 lc rgb c2 notitle, \
     ''  every ::1 using 1:8 with lines lw 2 lc rgb c3 title "A3 (δ_1)", \
     ''  every ::1 using 1:9 with points pt 9 ps 0.8 lc rgb c3 notitle, \
     ''  every ::1 using 1:11 with lines lw 2 lc rgb c4 title "A4 (δ_2)", \
     ''  every ::1 using 1:12 with points pt 13 ps 0.8 lc rgb c4 notitle
unset label 1

set ylabel "|X_{kb} − X_{th}| / X_{th}"
set logscale y
set yrange [1e-14:10]
set format y "10^{%L}"
set ytics 100
set mytics 10
set key bottom left box opaque samplen 2 font "Sans,9"
plot 0.1 with lines lw 1 dt 2 lc rgb "#555555" title "10 %", \
     csv every ::1 using 1:(abs($4)) with linespoints lw 1.5 pt 7 ps 0.5 \
         lc rgb c1 title "A1", \
     ''  every ::1 using 1:(abs($7)) with linespoints lw 1.5 pt 5 ps 0.45 \
         lc rgb c2 title "A2", \
     ''  every ::1 using 1:(abs($10)) with linespoints lw 1.5 pt 9 ps 0.6 \
         lc rgb c3 title "A3", \
     ''  every ::1 using 1:(abs($13)) with linespoints lw 1.5 pt 13 ps 0.6 \
         lc rgb c4 title "A4"
unset multiplot
unset output
EOF
cat >"$tmp/plot-hb.gp" <<'EOF'
# gnuplot -e "csv='...'; png='...'; ttl='...'; H='15'" plot-hb.gp
# columns of `ssi verify --harmonics H`: omega, then per A1..A4 the five
# X_kb, X_hb, X_th, err_X, err_X_hb (A1 from column 2)
set encoding utf8
set datafile separator ","
set terminal pngcairo size 900,500 enhanced font "Sans,10"
set output png
cols = "#1f77b4 #d62728 #2ca02c #9467bd"
set multiplot layout 1,2 title ttl font "Sans,12"
set xrange [0.2:2.4]
set xtics 0.4
set mxtics 2
set grid xtics ytics
set xlabel "Ω = ω/ω_x"
set ylabel "first-harmonic amplitude"
set yrange [0:*]
set key top right box opaque samplen 2 spacing 1.1 font "Sans,9"
set label 1 sprintf("thin: KB\ndashed: HB, H = %s\npoints: time history", H) \
    at graph 0.97, graph 0.58 right font "Sans,9"
plot for [q=0:3] csv every ::1 using 1:(column(2+5*q)) with lines lw 1 \
         lc rgb word(cols, q+1) notitle, \
     for [q=0:3] '' every ::1 using 1:(column(3+5*q)) with lines lw 2 dt 2 \
         lc rgb word(cols, q+1) title word("A1 A2 A3 A4", q+1), \
     for [q=0:3] '' every ::1 using 1:(column(4+5*q)) with points pt 7 ps 0.5 \
         lc rgb word(cols, q+1) notitle
unset label 1
set ylabel "|X − X_{th}| / X_{th}"
set logscale y
set yrange [1e-14:10]
set format y "10^{%L}"
set ytics 100
set mytics 10
set key bottom left box opaque samplen 2 font "Sans,8" maxrows 5
plot 0.1 with lines lw 1 dt 3 lc rgb "#555555" title "10 %", \
     for [q=0:3] csv every ::1 using 1:(abs(column(5+5*q))) with lines lw 1.5 \
         lc rgb word(cols, q+1) title "KB ".word("A1 A2 A3 A4", q+1), \
     for [q=0:3] '' every ::1 using 1:(abs(column(6+5*q))) with lines lw 1.5 dt 2 \
         lc rgb word(cols, q+1) title "HB ".word("A1 A2 A3 A4", q+1)
unset multiplot
unset output
EOF
for c in "${cases[@]}"; do
  read -r a h chi name label <<<"$c"
  if [ -n "$H" ]; then
    gnuplot -e "csv='$tmp/$name.csv'; png='$tmp/$name.png'; ttl='α = $a, $label'; H='$H'" \
      "$tmp/plot-hb.gp"
  else
    gnuplot -e "csv='$tmp/$name.csv'; png='$tmp/$name.png'; ttl='α = $a, $label'" \
      "$tmp/plot.gp"
  fi
  if [ ! -s "$tmp/$name.png" ]; then
    echo "verification-plots: gnuplot wrote no $name.png" >&2
    exit 3
  fi
done

# 3. publish
mkdir -p "$outdir"
for c in "${cases[@]}"; do
  read -r a h chi name _ <<<"$c"
  mv "$tmp/$name.csv" "$tmp/$name.png" "$outdir/"
done
echo "verification-plots: ${#cases[@]} cases (grid $grid) written to $outdir/"
