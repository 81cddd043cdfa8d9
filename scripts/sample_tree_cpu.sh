#!/usr/bin/env bash
# Every 30 s: the CPU seconds (utime+stime, /proc/PID/stat) of PID and of each of its descendants
# (the fork server, and a pipelined run's update process, which the fork server forked), until PID exits. Usage: sample_tree_cpu.sh PID OUT.
# Issue 14: the CPU a training run uses, measured outside it (train reports its own in state.json).
pid=$1; out=$2; tck=$(getconf CLK_TCK)
echo "# unix_time_s pid:cpu_s ...  (30-s samples of /proc/PID/stat utime+stime of the training process, then its descendants)" > "$out"
while kill -0 "$pid" 2>/dev/null; do
  line="$(date +%s.%N)"
  tree=$pid; frontier=$pid
  while [ -n "$frontier" ]; do
    kids=$(for f in $frontier; do pgrep -P "$f"; done); tree+=" $kids"; frontier=$kids
  done
  for p in $tree; do
    stat=$(cat /proc/$p/stat 2>/dev/null) || continue
    set -- ${stat#*) }  # fields after the command name: $12 utime, $13 stime
    line+=" $p:$(echo "scale=2; (${12} + ${13}) / $tck" | bc)"
  done
  echo "$line" >> "$out"
  sleep 30
done
