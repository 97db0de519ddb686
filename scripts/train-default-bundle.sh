#!/usr/bin/env bash
# The whole default obstacle bundle (resources/models/obstacles/) from nothing, by the project's own
# `ers train`: cascade + classifier head (PCA, wall SVM, stairs SVM) with hard-example mining, the mined
# verifier (svm-object.yml), and the three other members of the stage-2 ensemble (session 10's row-profile
# block P5 and a seed-2 member without the block, N2; session 15: a seed-3 member without the block, N3, in
# place of P5's seed-2 twin P6); session 20: N2 and N3 also train stage 1 again on their seed-2 / seed-3 rows
# (--stage1-member), the stage-1 members svm-wall-1.yml / svm-wall-2.yml. Nothing trained is taken from the
# shipped bundle. Hand-set run-time settings: the training (held-out figures, mining, the verifier) runs
# with the detection block of TRAIN_DETECTION (default resources/models/obstacles/training-detection.json: the shipped
# block of sessions 5-6 that the shipped head and verifier were trained with), given with --detection-from;
# at the end the bundle gets RUN_DETECTION's detection block and its cascade is cut to RUN_DETECTION's
# cascade.stages (default the shipped manifest's: session 12 ships 12 of 14 stages and the quarter grid),
# as was done to the shipped bundle (CASCADE_STAGES=N overrides the count; 0: keep all).
#
# Session 23: the shipped bundle also has stage 2's aligned view (pca.yml stairs_view_*, svm-stairs-view.yml)
# and the view / side-outline rules after the mean (manifest detection view_* / outline_*). VIEW=on trains
# the view as the shipped one's was (ers eval stage2-view, step 7) and keeps RUN_DETECTION's rule keys;
# VIEW=off drops the rule keys, so the recipe's bundle decides as the shipped one did before session 23.
# Session 24: step 7 runs beside N3 on P5's files and skips the command's held-out scoring (the same files),
# and the cascade trainer's stump search is twice as fast (the same cascade): the whole recipe with the view
# took 8 min 15 s idle, so VIEW=on is the default.
#
#   scripts/train-default-bundle.sh OUT_DIR
#
# Environment: ERS (the ers binary; default build/bin/ers), WORK (scratch; default OUT_DIR.work, removed
# first), TRAIN_DETECTION, RUN_DETECTION, CASCADE_STAGES (above), SECOND_LOOK_MARGIN (below), VIEW (above),
# MODE=parallel (default) | serial. parallel: the simulated frames are drawn once into a cache
# (ERS_TRAIN_CACHE, read back bit for bit by every later step that asks for the same frames), the
# mining / verifier / seed-2 frames are drawn by a niced job while the cascade trains, and the four steps
# after the head (verifier, P5 -> N3, N2) run side by side. serial: the steps one after the other on 2
# threads, no cache (the old way). Both give the same files (the frames, hence every output, do not depend
# on the thread count or on the cache: TrainingDeterminism, docs/recognition.md "Session 12").
# Per step: WORK/<step>.log (the trainer's lines) and WORK/<step>.time (/usr/bin/time -v); a summary of
# wall / user / sys per step is printed at the end and written to WORK/timings.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:?usage: scripts/train-default-bundle.sh OUT_DIR}
ERS=${ERS:-build/bin/ers}
WORK=${WORK:-$OUT.work}
TRAIN_DETECTION=${TRAIN_DETECTION:-resources/models/obstacles/training-detection.json}
RUN_DETECTION=${RUN_DETECTION:-resources/models/obstacles/manifest.json}
MODE=${MODE:-parallel}
VIEW=${VIEW:-on}
case "$VIEW" in on | off) ;; *) echo "VIEW must be on or off, not '$VIEW'" >&2; exit 2 ;; esac
[ -x "$ERS" ] || { echo "no ers binary at $ERS (set ERS=...)" >&2; exit 2; }
# the manifest's JSON, the timings, the cascade cut, each step's figures, stopping the prerender job
for tool in jq bc python3 /usr/bin/time pgrep; do
  command -v "$tool" > /dev/null || { echo "needs $tool (scripts/setup.sh installs it)" >&2; exit 2; }
done
rm -rf "$WORK" "$OUT"
mkdir -p "$WORK"
jq '{detection: .detection}' "$TRAIN_DETECTION" > "$WORK/detection.json"
# read now: OUT_DIR may be the shipped bundle itself
jq '{detection: .detection, stages: (.cascade.stages // 0)}' "$RUN_DETECTION" > "$WORK/run-detection.json"
CASCADE_STAGES=${CASCADE_STAGES:-$(jq -r .stages "$WORK/run-detection.json")}
# The verifier's second look (session 14): a box the verifier rejects is accepted when its unwidened look's
# margin exceeds second_look_margin. RUN_DETECTION's 1.4 was set on the shipped verifier; on the recipe's
# verifier 1.0 brings back more of the plaster ramp 900001103 (docs/recognition.md "Session 15").
# SECOND_LOOK_MARGIN=run keeps RUN_DETECTION's value.
SECOND_LOOK_MARGIN=${SECOND_LOOK_MARGIN:-1.0}
[ "$SECOND_LOOK_MARGIN" != run ] ||
  SECOND_LOOK_MARGIN=$(jq -r '.detection.second_look_margin // "unset"' "$WORK/run-detection.json")
T0=$(date +%s.%N)

# The options every step shares: session 5's cascade / session 8's head command (manifest made_by), but
# the cascade trained to the 12 stages that run, at a held-out hit rate of 0.9875 per stage instead of 0.99
# (session 13: at 0.99 this cascade fires on about twice the obstacle-free frames of the session-5 one,
# most of the none gap; docs/recognition.md "Session 13"). The later steps reuse the cascade.
COMMON=(--per-class 400 --frames-per-draw 1 --components 50 --min-size 80 --min-hit-rate 0.9875 --stages 12 --max-weak 60
        --negatives 4000 --scale-factor 1.25 --min-neighbors 24 --classifier-detections 2
        --classifier-all-frames --contrast equalize --svm-C 10 --svm-gamma 1
        --detection-from "$WORK/detection.json" --roi-widen 1.6 --mine-rounds 2 --mine-pool 400
        --mine-source streams)
# The verifier's mining pools draw their obstacle-free frames from people-crossing only (session 14's V1: the
# recipe's verifier let seed 2's people-crossing frames through; kept in session 15).
VERIFIER=(--frames-per-draw 1 --verifier-cv --verifier-all-frames --verifier-jitter 4 --verifier-mine-rounds 2
          --verifier-mine-obstacles 600 --verifier-mine-scenarios people-crossing)
PROFILE=(--stairs-profile 16,16,0.3 --stairs-profile-groups)
# A plumbing test only (not the recipe): TRAIN_EXTRA / VERIFIER_EXTRA are appended (the last value of an
# option wins), e.g. TRAIN_EXTRA="--per-class 24 --stages 3 --max-weak 10 --negatives 200 --mine-pool 12".
read -r -a extra <<< "${TRAIN_EXTRA:-}"
read -r -a vextra <<< "${VERIFIER_EXTRA:-}"
COMMON+=("${extra[@]}")
VERIFIER+=("${vextra[@]}")

# step NAME CMD...: runs CMD under /usr/bin/time -v, its output in WORK/NAME.log.
step() {
  local name=$1
  shift
  echo "[$(date -u +%T)] $name: start" >&2
  if ! /usr/bin/time -v -o "$WORK/$name.time" "$@" > "$WORK/$name.log" 2>&1; then
    echo "[$(date -u +%T)] $name: FAILED (see $WORK/$name.log)" >&2
    return 1
  fi
  echo "[$(date -u +%T)] $name: done" >&2
}

# cut_cascade FILE: FILE's cascade cut to its first CASCADE_STAGES stages (0: all; the XML's first stages and
# stageNum; features unused by the kept stages stay in the file); prints the kept stages / weak count as JSON.
cut_cascade() {
  python3 - "$1" "$CASCADE_STAGES" <<'PY'
import json, sys
import xml.etree.ElementTree as ET
path, k = sys.argv[1], int(sys.argv[2])
tree = ET.parse(path)
cascade = tree.getroot().find("cascade")
stages = cascade.find("stages")
kept = list(stages)
if 0 < k < len(kept):
    for st in kept[k:]:
        stages.remove(st)
    kept = kept[:k]
    cascade.find("stageNum").text = str(k)
    tree.write(path, xml_declaration=True, encoding="utf-8")
weak = sum(int(st.find("maxWeakCount").text) for st in kept)
print(json.dumps({"stages": len(kept), "weak_classifiers": weak}))
PY
}

if [ "$MODE" = serial ]; then
  TH=2
  unset ERS_TRAIN_CACHE
else
  TH=1
  export ERS_TRAIN_CACHE="$WORK/cache"
fi

# 1. cascade + head (PCA, wall SVM, stairs SVM without the block; 2 mining rounds), seed 1.
#    parallel: the frames the later steps draw are drawn meanwhile, niced, on the idle share of the cores.
# The frames come in the order the steps ask for them: the head's mining pools (after its cascade), the
# seed-2 data (N2), the verifier-mining pools, the seed-2 mining pools, the seed-3 data and pools (N3). The
# later steps do not wait for this job: a set it has not drawn yet they draw themselves (and cache).
PRE=""
if [ "$MODE" != serial ]; then
  pre() {
    local name=$1 seed=$2 what=$3
    step "prerender-$name" nice -n 10 "$ERS" train --out "$WORK/pre" "${COMMON[@]}" "${VERIFIER[@]:2}" \
      --seed "$seed" --threads 1 --prerender "$what"
  }
  (pre s1-mining 1 mining && pre s2-data 2 data && pre s1-verifier 1 verifier && pre s2-mining 2 mining &&
    pre s3-data 3 data && pre s3-mining 3 mining) &
  PRE=$!
fi
step head "$ERS" train --out "$WORK/A" "${COMMON[@]}" --seed 1 --threads 2
cp -r "$WORK/A" "$WORK/V"

# 2. the verifier (svm-object.yml) on the head's bundle, with 2 verifier-mining rounds.
# 3. P5: stage 2 with the row-profile block on the head's PCA and stage 1 (seed 1), then N3: stage 2 without
#    the block, seed 3 (session 15: in place of P6, P5's seed-2 twin: one block member of four, not two).
# 4. N2: stage 2 without the block, seed 2.
# N3 and N2 also train a stage-1 SVM on their own rows after their mining (which keeps A's stage 1, so their
# svm-stairs.yml is as without it): the stage-1 members (session 20: seed 1's slope called wall, 900001100).
verifier() { step verifier "$ERS" train --verifier-only --models "$WORK/V" "${VERIFIER[@]}" --threads "$1"; }
p5() {
  step p5 "$ERS" train --out "$WORK/P5" "${COMMON[@]}" --seed 1 --threads "$1" --reuse-cascade "$WORK/A" \
    --stage2-from "$WORK/A" "${PROFILE[@]}"
}
n3() {
  step n3 "$ERS" train --out "$WORK/N3" "${COMMON[@]}" --seed 3 --threads "$1" --reuse-cascade "$WORK/A" \
    --stage2-from "$WORK/A" --stage1-member
}
n2() {
  step n2 "$ERS" train --out "$WORK/N2" "${COMMON[@]}" --seed 2 --threads "$1" --reuse-cascade "$WORK/A" \
    --stage2-from "$WORK/A" --stage1-member
}
# 7. (VIEW=on) the aligned view (docs/recognition.md "Session 21", "Session 23", "Session 24"): trained on
#    the cascade boxes of the bundle as it will run, i.e. P5's files (the bundle's cascade, pca.yml,
#    svm-wall.yml, svm-stairs.yml) with the cascade cut and RUN_DETECTION's detection block (the boxes
#    depend on nothing else), and written into P5's pca.yml. `--seeds none`: the command's held-out scoring
#    (half its time, and not read by the training) is skipped. So it runs as soon as P5 is done, beside N3.
view_step() {
  mkdir -p "$WORK/VB"
  cp "$WORK/P5/"{cascade.xml,pca.yml,svm-wall.yml,svm-stairs.yml} "$WORK/VB/"
  cut_cascade "$WORK/VB/cascade.xml" > /dev/null
  jq --slurpfile r "$WORK/run-detection.json" '.detection = $r[0].detection' "$WORK/P5/manifest.json" \
    > "$WORK/VB/manifest.json"
  step view "$ERS" eval stage2-view --models "$WORK/VB" --write-bundle "$WORK/VIEW" "${VIEW_ARGS[@]}" \
    --threads "$1"
}
VIEW_ARGS=(--detections 2 --align-columns --width 64 --height 24 --components 30 --per-class 400 --seeds none)
p5_then() {  # P5, then N3 (and the view beside it)
  p5 1 || return 1
  [ "$VIEW" = on ] || { n3 1; return; }
  n3 1 &
  local j=$! rc=0
  view_step 2 || rc=1
  wait "$j" || rc=1
  return $rc
}
if [ "$MODE" = serial ]; then
  verifier 2
  p5 2
  n3 2
  n2 2
  [ "$VIEW" = off ] || view_step 2
else
  verifier 2 &
  J1=$!
  p5_then &
  J2=$!
  n2 1 &
  J3=$!
  rc=0
  wait $J1 || rc=1
  wait $J2 || rc=1
  wait $J3 || rc=1
  [ $rc = 0 ] || { echo "a step failed" >&2; exit 1; }
  # The steps are done, and what the prerender job had not drawn by then they drew themselves: on a loaded
  # machine it may still be rendering sets nobody will read (session 20: it held the script up and left a
  # cut-off .time file). Stop it and its children.
  if [ -n "$PRE" ] && kill -0 "$PRE" 2> /dev/null; then
    kill_tree() {
      local child
      for child in $(pgrep -P "$1"); do kill_tree "$child"; done
      kill "$1" 2> /dev/null || true
    }
    echo "the steps are done: stopping the prerender job" >&2
    kill_tree "$PRE"
  fi
  [ -z "$PRE" ] || wait "$PRE" 2> /dev/null || true
fi
T1=$(date +%s.%N)

# 5. the bundle: P5's cascade (the head's), pca.yml (the head's PCA + the block) and svm-wall.yml (the
#    head's), its svm-stairs.yml; the verifier; members 1..3 = the head's, N2's, N3's svm-stairs.yml;
#    stage-1 members 1, 2 = N2's, N3's svm-wall.yml.
mkdir -p "$OUT"
cp "$WORK/P5/"{cascade.xml,pca.yml,svm-wall.yml,svm-stairs.yml} "$OUT/"
cp "$WORK/V/svm-object.yml" "$OUT/"
[ ! -f "$WORK/V/pca-object.yml" ] || cp "$WORK/V/pca-object.yml" "$OUT/"
cp "$WORK/A/svm-stairs.yml" "$OUT/svm-stairs-1.yml"
cp "$WORK/N2/svm-stairs.yml" "$OUT/svm-stairs-2.yml"
cp "$WORK/N3/svm-stairs.yml" "$OUT/svm-stairs-3.yml"
cp "$WORK/N2/svm-wall.yml" "$OUT/svm-wall-1.yml"
cp "$WORK/N3/svm-wall.yml" "$OUT/svm-wall-2.yml"

# Per-step figures from /usr/bin/time -v: wall (h:mm:ss or m:ss), user, sys seconds.
secs() { awk -F: '{ if (NF == 3) print $1 * 3600 + $2 * 60 + $3; else print $1 * 60 + $2 }'; }
timings=$WORK/timings.txt
: > "$timings"
steps_json="{}"
for f in "$WORK"/*.time; do
  name=$(basename "$f" .time)
  # A step stopped before it ended (the prerender job above) has no figures.
  grep -q 'Elapsed (wall clock)' "$f" || { echo "$name: stopped before it ended, no figures" >&2; continue; }
  wall=$(grep 'Elapsed (wall clock)' "$f" | sed 's/.*): //' | secs)
  user=$(grep 'User time' "$f" | awk '{print $NF}')
  sys=$(grep 'System time' "$f" | awk '{print $NF}')
  printf '%-14s wall %7.1f s  user %7.1f s  sys %5.1f s\n' "$name" "$wall" "$user" "$sys" >> "$timings"
  steps_json=$(jq -c --arg n "$name" --argjson w "$wall" --argjson u "$user" --argjson s "$sys" \
    '. + {($n): {wall_s: $w, user_s: $u, sys_s: $s}}' <<< "$steps_json")
done
total=$(echo "$T1 - $T0" | bc)
printf 'total (steps 1-4, and 7 with VIEW=on) wall %.1f s, mode %s, view %s, load average at the end: %s\n' "$total" "$MODE" \
  "$VIEW" "$(cut -d' ' -f1-3 /proc/loadavg)" >> "$timings"
cat "$timings"

member() {  # member FILE DIR READS_PROFILE SEED: a stairs_ensemble entry from DIR's manifest
  jq -c --arg f "$1" --argjson p "$3" --argjson s "$4" \
    '{file: $f, reads_profile: $p, kernel: .kernels.stairs, data_seed: $s, mining: .mining}' "$2/manifest.json"
}
members=$(jq -s -c '.' <(member svm-stairs.yml "$WORK/P5" true 1) <(member svm-stairs-1.yml "$WORK/A" false 1) \
  <(member svm-stairs-2.yml "$WORK/N2" false 2) <(member svm-stairs-3.yml "$WORK/N3" false 3))
wall_member() {  # wall_member FILE DIR SEED: a wall_ensemble entry
  jq -c --arg f "$1" --argjson s "$3" '{file: $f, kernel: .kernels.wall, data_seed: $s, mining: .mining}' "$2/manifest.json"
}
wall_members=$(jq -s -c '.' <(wall_member svm-wall.yml "$WORK/A" 1) <(wall_member svm-wall-1.yml "$WORK/N2" 2) \
  <(wall_member svm-wall-2.yml "$WORK/N3" 3))
rev=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
made_by="scripts/train-default-bundle.sh (MODE=$MODE) at commit $rev: every file trained from nothing by ers \
train; training with the detection block of $TRAIN_DETECTION; at the end the detection block of $RUN_DETECTION \
and the cascade cut to its first $CASCADE_STAGES stages (0: all). head (cascade, pca.yml's PCA, svm-wall.yml, svm-stairs-1.yml): \
ers train --out A ${COMMON[*]} --seed 1 --threads 2 (--detection-from: that detection block); verifier \
(svm-object.yml): ers train --verifier-only --models A ${VERIFIER[*]}; svm-stairs.yml + pca.yml's block \
(P5): ers train --out P5 ${COMMON[*]} --seed 1 --reuse-cascade A --stage2-from A ${PROFILE[*]}; \
svm-stairs-2.yml / svm-stairs-3.yml: the same with --seed 2 / --seed 3 and without --stairs-profile, with \
--stage1-member (their svm-wall.yml: svm-wall-1.yml / svm-wall-2.yml); \
detection second_look_margin $SECOND_LOOK_MARGIN. Steps 1-4 took $(printf '%.0f' "$total") s wall \
(docs/recognition.md, 'Session 12', 'Session 13', 'Session 15' and 'Session 20')."
made_by=$(sed "s|$WORK/||g" <<< "$made_by")
jq --slurpfile v "$WORK/V/manifest.json" --argjson members "$members" --argjson wmembers "$wall_members" \
   --argjson steps "$steps_json" \
   --arg made_by "$made_by" --arg mode "$MODE" --argjson total "$total" \
  '.verifier = $v[0].verifier | del(.stage2_from) | .stairs_ensemble = {decision: "mean of the stage-2 SVMs decision values (svm-stairs.yml and svm-stairs-1..3.yml)", members: $members}
   | .wall_ensemble = {decision: "mean of the stage-1 SVMs decision values (svm-wall.yml and svm-wall-1..2.yml)", members: $wmembers}
   | .recipe_time = {mode: $mode, total_wall_s: $total, steps: $steps} | .made_by = $made_by' \
  "$WORK/P5/manifest.json" > "$OUT/manifest.json"
# 6. the run-time settings: RUN_DETECTION's detection block (second_look_margin: SECOND_LOOK_MARGIN); the cascade cut to its first CASCADE_STAGES
#    stages (the XML's first stages and stageNum; features unused by the kept stages stay in the file).
cp "$OUT/cascade.xml" "$WORK/cascade-trained.xml"
cut_cascade "$OUT/cascade.xml" > "$WORK/cascade-cut.json"
jq --slurpfile r "$WORK/run-detection.json" --slurpfile c "$WORK/cascade-cut.json" --arg slm "$SECOND_LOOK_MARGIN" \
  '.detection = $r[0].detection
   | if $slm == "unset" then . else .detection.second_look_margin = ($slm | tonumber) end
   | .cascade.trained_stages = .cascade.stages
   | .cascade.trained_weak_classifiers = .cascade.weak_classifiers | .cascade.stages = $c[0].stages
   | .cascade.weak_classifiers = $c[0].weak_classifiers' "$OUT/manifest.json" > "$WORK/manifest.json"
mv "$WORK/manifest.json" "$OUT/manifest.json"
# 7. the aligned view (VIEW=on; trained beside N3, above): its pca.yml (P5's with the view) and SVM.
if [ "$VIEW" = on ]; then
  cp "$WORK/VIEW/"{pca.yml,svm-stairs-view.yml} "$OUT/"
  jq --arg args "${VIEW_ARGS[*]}" '.made_by += " Step 7 (VIEW=on, beside N3; in the steps'"'"' time): pca.yml stairs_view_* and svm-stairs-view.yml: ers eval stage2-view --models VB --write-bundle DIR \($args) --threads 2, VB = P5'"'"'s cascade (cut), pca.yml, svm-wall.yml, svm-stairs.yml and this detection block; the detection block'"'"'s view_* / outline_* rule keys kept."' \
    "$OUT/manifest.json" > "$WORK/manifest.json"
else
  jq '.detection |= with_entries(select(.key | test("^(view|outline)_") | not))
      | .made_by += " VIEW=off: no aligned view, the detection block'"'"'s view_* / outline_* rule keys dropped."' \
    "$OUT/manifest.json" > "$WORK/manifest.json"
fi
mv "$WORK/manifest.json" "$OUT/manifest.json"
"$ERS" recognize sim:stairs-ahead,seed=1 --frames 3 --models "$OUT" --jsonl "$WORK/recognize-check.jsonl" > /dev/null
echo "wrote $OUT (check: $(wc -l < "$WORK/recognize-check.jsonl") frames recognised, $WORK/recognize-check.jsonl)"
