// Offline checks of the sharded Monte-Carlo manifests (docker/k8s/montecarlo), run by
// scripts/test_deploy.sh manifests:
//   node scripts/deploy/validate_k8s_montecarlo.mjs docker/k8s/montecarlo
// 1. every document valid against the Kubernetes API schema of its kind (kubernetes-models);
// 2. the campaign's own rules: an Indexed Job whose completions are the shard count HEAVE_SHARDS its
//    command passes to `heave montecarlo --shard ${JOB_COMPLETION_INDEX}/${HEAVE_SHARDS}`, no more
//    shards than runs, partials written to the shared claim that the merge Job reads with
//    `heave montecarlo-merge`, the campaign a Monte-Carlo request without a shard, the image's
//    non-root user, resources, and a kustomization that lists the shards' manifests (not the merge,
//    which is applied once they are complete).
// Exits 1 listing every problem.
import fs from "node:fs";
import path from "node:path";
import { loadManifests } from "./k8s_manifests.mjs";
import { Job } from "kubernetes-models/batch/v1";
import { PersistentVolumeClaim } from "kubernetes-models/v1";

const models = { "batch/v1/Job": Job, "v1/PersistentVolumeClaim": PersistentVolumeClaim };
const IMAGE_UID = 10001; // USER in docker/Dockerfile

const dir = process.argv[2];
if (!dir) {
  console.error("usage: validate_k8s_montecarlo.mjs DIR");
  process.exit(2);
}
const problems = [];
const problem = (where, what) => problems.push(`${where}: ${what}`);

const { objects, kustomization } = loadManifests(dir, models, problem);

const jobs = objects.filter((o) => o.obj.kind === "Job");
const shards = jobs.find((j) => j.obj.spec.completionMode === "Indexed");
const merge = jobs.find((j) => j !== shards);
const pvc = objects.find((o) => o.obj.kind === "PersistentVolumeClaim");
if (!shards) problem(dir, "no Indexed Job (completionMode: Indexed) for the shards");
if (!merge) problem(dir, "no merge Job");
if (!pvc) problem(dir, "no PersistentVolumeClaim for the partial results");

// The campaign: the ConfigMap the kustomization generates from campaign.json.
const generated = kustomization?.obj.configMapGenerator?.[0];
let runs = NaN;
if (!generated) problem(kustomization?.file ?? dir, "no configMapGenerator for the campaign");
else {
  for (const f of generated.files ?? []) {
    try {
      const req = JSON.parse(fs.readFileSync(path.join(dir, f), "utf8"));
      runs = req.monte_carlo?.runs ?? 100;
      if (req.monte_carlo?.shard !== undefined) problem(f, "the campaign names a shard: the Job chooses it");
    } catch (e) {
      problem(f, `not a JSON request: ${e.message}`);
    }
  }
}

const container = (job) => job.obj.spec.template.spec.containers[0];
const mountOf = (job, claim) => {
  const vol = (job.obj.spec.template.spec.volumes ?? []).find((v) => v.persistentVolumeClaim?.claimName === claim);
  return vol && (container(job).volumeMounts ?? []).find((m) => m.name === vol.name);
};
for (const job of jobs) {
  const { where } = job;
  const pod = job.obj.spec.template.spec;
  const c = container(job);
  if (!["Never", "OnFailure"].includes(pod.restartPolicy)) problem(where, `restartPolicy ${pod.restartPolicy}`);
  const sc = { ...pod.securityContext, ...c.securityContext };
  if (sc.runAsNonRoot !== true) problem(where, "runAsNonRoot is not true");
  if (sc.runAsUser !== undefined && sc.runAsUser !== IMAGE_UID) problem(where, `runAsUser ${sc.runAsUser} is not the image's ${IMAGE_UID}`);
  if (c.securityContext?.readOnlyRootFilesystem !== true) problem(where, "the root filesystem is writable");
  for (const res of ["cpu", "memory"]) {
    if (c.resources?.requests?.[res] === undefined || c.resources?.limits?.[res] === undefined) {
      problem(where, `no ${res} request and limit`);
    }
  }
  if (pvc && !mountOf(job, pvc.obj.metadata.name)) problem(where, `does not mount the claim ${pvc.obj.metadata.name}`);
}
if (shards) {
  const { where, obj } = shards;
  const k = obj.spec.completions;
  const c = container(shards);
  const env = Number((c.env ?? []).find((e) => e.name === "HEAVE_SHARDS")?.value);
  if (env !== k) problem(where, `HEAVE_SHARDS ${env} is not the Job's completions ${k}`);
  if (!(obj.spec.parallelism >= 1 && obj.spec.parallelism <= k)) problem(where, `parallelism ${obj.spec.parallelism} outside 1..${k}`);
  if (k > runs) problem(where, `${k} shards for a campaign of ${runs} runs`);
  const script = (c.command ?? []).concat(c.args ?? []).join(" ");
  if (!script.includes('--shard "${JOB_COMPLETION_INDEX}/${HEAVE_SHARDS}"')) {
    problem(where, "the command does not pass --shard ${JOB_COMPLETION_INDEX}/${HEAVE_SHARDS}");
  }
  const mount = pvc && mountOf(shards, pvc.obj.metadata.name);
  if (mount && !script.includes(`${mount.mountPath}/part-\${JOB_COMPLETION_INDEX}.json`)) {
    problem(where, `the shard does not write ${mount.mountPath}/part-\${JOB_COMPLETION_INDEX}.json`);
  }
  const campaign = (obj.spec.template.spec.volumes ?? []).find((v) => v.configMap?.name === generated?.name);
  if (!campaign) problem(where, `does not mount the campaign ConfigMap ${generated?.name}`);
}
if (merge && pvc) {
  const mount = mountOf(merge, pvc.obj.metadata.name);
  const script = (container(merge).command ?? []).join(" ");
  if (mount && !script.includes(`heave montecarlo-merge ${mount.mountPath}/part-*.json`)) {
    problem(merge.where, `the command does not merge ${mount.mountPath}/part-*.json`);
  }
}
if (pvc && !(pvc.obj.spec.accessModes ?? []).includes("ReadWriteMany")) {
  problem(pvc.where, "the shards' pods may run on different nodes: the claim needs ReadWriteMany");
}
if (!kustomization) problem(dir, "no kustomization.yaml");
else {
  const listed = new Set(kustomization.obj.resources ?? []);
  for (const o of objects) {
    if (o === merge && listed.has(o.file)) problem(kustomization.file, `lists ${o.file}: the merge must wait for the shards`);
    if (o !== merge && !listed.has(o.file)) problem(kustomization.file, `does not list ${o.file}`);
  }
  for (const f of listed) if (!fs.existsSync(path.join(dir, f))) problem(kustomization.file, `lists ${f}, which does not exist`);
}

if (problems.length) {
  for (const p of problems) console.error(`k8s montecarlo: ${p}`);
  process.exit(1);
}
console.log(`k8s montecarlo: ${objects.length} objects valid; an Indexed Job of ${shards.obj.spec.completions} shards of ${runs} runs, its merge and the shared claim consistent`);
