#!/usr/bin/env bash
# A campaign as K parallel processes (scripts/montecarlo_shards.sh) and as K requests to a running
# `heave serve` (POST /api/v1/montecarlo with "shard"), each merged with `heave montecarlo-merge`,
# against the single-process answer: identical except "threads" (run by scripts/test.sh).
source "$(dirname "$0")/lib.sh"
[ -x "$HEAVE_BUILD/server/heave" ] || heave_configure_and_build
apt_ensure "${HEAVE_SERVICE_TEST_PACKAGES[@]}"
heave="$HEAVE_BUILD/server/heave"
work="$(mktemp -d)" log="$(mktemp)"
trap 'heave_serve_stop "${HEAVE_SERVE_PID:-}"; rm -rf "$work" "$log"' EXIT
fail() { echo "heave: montecarlo shards: $*" >&2; exit 1; }

# Section 5's campaign, 300 runs with bands, with a power model (energy_wh percentiles).
cat > "$work/campaign.json" <<'END'
{"vehicle": {"preset": "remus-like"}, "thrust": {"min_n": -20, "max_n": 20}, "target_depth_m": 10,
 "actuator": {"min_n": -40, "max_n": 40},
 "disturbance": {"sine": {"amplitude_n": 2, "frequency_hz": 0.1}, "random": {"rms_n": 0.5}},
 "sensor": {"noise_m": 0.002}, "estimator": {"kind": "observer", "bandwidth_rad_s": 8},
 "simulation": {"controller_rate_hz": 100},
 "envelope": {"max_depth_m": 10.015, "max_breach_probability": 0.05},
 "power": {"hotel_w": 40, "thrusters": {"disk_area_m2": 0.005, "efficiency": 0.5}},
 "monte_carlo": {"runs": 300, "seed": 1, "band_points": 20}, "series_points": 0}
END
same() {  # same JSON except "threads"
  python3 - "$1" "$2" <<'END'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for d in (a, b):
    d.pop("threads", None)
sys.exit(0 if a == b else 1)
END
}
"$heave" montecarlo "$work/campaign.json" > "$work/whole.json" || fail "the campaign was refused"
# The energy percentiles (issue 15) are part of the answer the merges must give.
python3 -c 'import json,sys; e=json.load(open(sys.argv[1]))["energy_wh"]; sys.exit(0 if e["min"] < e["max"] else 1)' \
  "$work/whole.json" || fail "the campaign's answer has no energy_wh percentiles"
for k in 3 4; do
  "$HEAVE_ROOT/scripts/montecarlo_shards.sh" "$work/campaign.json" "$k" "$work/cli-$k" > "$work/merged-$k.json" ||
    fail "$k processes did not merge"
  same "$work/whole.json" "$work/merged-$k.json" || fail "$k processes merged to another answer"
  echo "heave: montecarlo shards: $k parallel processes merge to the single-process answer" >&2
done

# The Kubernetes Job's own campaign with the Job's own shard count (docker/k8s/montecarlo): every shard
# must pass the cost bound (a shard of too many runs is refused there, and the Job would fail).
k8s="$HEAVE_ROOT/docker/k8s/montecarlo"
job_shards=$(sed -n '/name: HEAVE_SHARDS/{n;s/.*value: "\([0-9]*\)".*/\1/p}' "$k8s/job.yaml")
[[ "$job_shards" =~ ^[1-9][0-9]*$ ]] || fail "cannot read HEAVE_SHARDS from $k8s/job.yaml"
"$HEAVE_ROOT/scripts/montecarlo_shards.sh" "$k8s/campaign.json" "$job_shards" > "$work/k8s.json" ||
  fail "the Kubernetes Job's campaign ($k8s/campaign.json) does not run as its $job_shards shards"
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); c=json.load(open(sys.argv[2])); sys.exit(0 if r["runs"] == c["monte_carlo"]["runs"] else 1)' \
  "$work/k8s.json" "$k8s/campaign.json" || fail "the Kubernetes Job's campaign merged to another number of runs"
echo "heave: montecarlo shards: the Kubernetes Job's campaign runs as its $job_shards shards" >&2

heave_serve "$log"
curls=()
for i in 0 1 2; do
  python3 - "$work/campaign.json" "$i" > "$work/request-$i.json" <<'END'
import json, sys
r = json.load(open(sys.argv[1]))
r["monte_carlo"]["shard"] = {"index": int(sys.argv[2]), "count": 3}
print(json.dumps(r))
END
  curl -sf -H 'Content-Type: application/json' --data-binary "@$work/request-$i.json" \
    "$HEAVE_SERVE_URL/api/v1/montecarlo" > "$work/http-$i.json" &
  curls+=($!)
done
for pid in "${curls[@]}"; do wait "$pid" || fail "a shard request to $HEAVE_SERVE_URL failed"; done
"$heave" montecarlo-merge "$work"/http-{2,0,1}.json > "$work/merged-http.json" || fail "the HTTP shards did not merge"
same "$work/whole.json" "$work/merged-http.json" || fail "the HTTP shards merged to another answer"
echo "heave: montecarlo shards: 3 POST /api/v1/montecarlo shards merge to the single-process answer" >&2
"$heave" montecarlo-merge "$work"/http-{0,1}.json > /dev/null 2>&1 && fail "two of three shards merged"
echo "heave: montecarlo shards: an incomplete set of shards is refused" >&2
