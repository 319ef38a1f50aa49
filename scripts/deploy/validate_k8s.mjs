// Offline checks of the Kubernetes manifests (docker/k8s), run by scripts/test_deploy.sh:
//   node scripts/deploy/validate_k8s.mjs docker/k8s
// 1. every document is valid against the Kubernetes API schema of its kind (kubernetes-models,
//    generated from Kubernetes' OpenAPI: types, required fields, enums; unknown fields are not
//    caught, as with kubeconform without --strict);
// 2. the deployment's own rules: probes on /readyz and /healthz at the container's port, resource
//    requests and limits, selectors that select the pods, an autoscaler aimed at the Deployment,
//    a non-root user as in docker/Dockerfile, a grace period that covers preStop and the drain.
// Exits 1 listing every problem.
import fs from "node:fs";
import path from "node:path";
import { loadManifests } from "./k8s_manifests.mjs";
import { Deployment } from "kubernetes-models/apps/v1";
import { Service } from "kubernetes-models/v1";
import { HorizontalPodAutoscaler } from "kubernetes-models/autoscaling/v2";
import { PodDisruptionBudget } from "kubernetes-models/policy/v1";

const models = {
  "apps/v1/Deployment": Deployment,
  "v1/Service": Service,
  "autoscaling/v2/HorizontalPodAutoscaler": HorizontalPodAutoscaler,
  "policy/v1/PodDisruptionBudget": PodDisruptionBudget,
};
const IMAGE_UID = 10001; // USER in docker/Dockerfile
const HEAVE_DRAIN_BOUND_S = 10; // heave's exit bound after SIGTERM: its --request-timeout (default 10 s)

const dir = process.argv[2];
if (!dir) {
  console.error("usage: validate_k8s.mjs DIR");
  process.exit(2);
}
const problems = [];
const problem = (where, what) => problems.push(`${where}: ${what}`);
const ok = [];

const { objects, kustomization } = loadManifests(dir, models, problem);
ok.push(`${objects.length} objects valid against the Kubernetes API schemas`);

const one = (kind) => {
  const found = objects.filter((o) => o.obj.kind === kind);
  if (found.length !== 1) problem(dir, `expected one ${kind}, found ${found.length}`);
  return found[0];
};
const matches = (selector, labels) =>
  selector && Object.keys(selector).length > 0 && Object.entries(selector).every(([k, v]) => labels?.[k] === v);

// Kubernetes quantities: CPU in cores ("250m", "1"), memory in bytes ("64Mi", "1G").
const quantity = (q) => {
  const m = /^([0-9.]+)(m|k|M|G|T|Ki|Mi|Gi|Ti)?$/.exec(String(q));
  if (!m) return NaN;
  const scale = { m: 1e-3, k: 1e3, M: 1e6, G: 1e9, T: 1e12, Ki: 2 ** 10, Mi: 2 ** 20, Gi: 2 ** 30, Ti: 2 ** 40 };
  return Number(m[1]) * (m[2] ? scale[m[2]] : 1);
};

// --- Deployment ------------------------------------------------------------------------------------
const dep = one("Deployment");
const podLabels = dep?.obj.spec.template.metadata?.labels;
if (dep) {
  const { where, obj } = dep;
  const spec = obj.spec;
  const pod = spec.template.spec;
  if (!matches(spec.selector.matchLabels, podLabels)) problem(where, "spec.selector does not select the pod template's labels");
  if (spec.replicas !== undefined) problem(where, "spec.replicas is set: the HorizontalPodAutoscaler owns the replica count");
  if (spec.strategy?.rollingUpdate?.maxUnavailable !== 0) problem(where, "rolling updates may take serving pods away (maxUnavailable is not 0)");
  const c = pod.containers.find((x) => x.name === "heave");
  if (!c) problem(where, "no container named heave");
  else {
    const http = (c.ports ?? []).find((p) => p.containerPort === 8080);
    if (!http) problem(where, "the container does not declare port 8080 (the image's HEAVE_PORT)");
    const portOk = (port) => port === 8080 || (http && port === http.name);
    for (const [probe, wanted] of [["readinessProbe", "/readyz"], ["livenessProbe", "/healthz"]]) {
      const p = c[probe];
      if (!p?.httpGet) problem(where, `${probe} is not an httpGet probe`);
      else {
        if (p.httpGet.path !== wanted) problem(where, `${probe} asks ${p.httpGet.path}, not ${wanted}`);
        if (!portOk(p.httpGet.port)) problem(where, `${probe} port ${p.httpGet.port} is not the container's 8080`);
      }
    }
    const r = c.resources ?? {};
    for (const res of ["cpu", "memory"]) {
      const req = r.requests?.[res], lim = r.limits?.[res];
      if (req === undefined) problem(where, `no ${res} request`);
      if (lim === undefined) problem(where, `no ${res} limit`);
      if (req !== undefined && lim !== undefined && !(quantity(req) <= quantity(lim))) {
        problem(where, `${res} request ${req} exceeds (or cannot be compared with) its limit ${lim}`);
      }
    }
    const sc = { ...pod.securityContext, ...c.securityContext };
    if (sc.runAsNonRoot !== true) problem(where, "runAsNonRoot is not true");
    if (sc.runAsUser !== undefined && sc.runAsUser !== IMAGE_UID) problem(where, `runAsUser ${sc.runAsUser} is not the image's ${IMAGE_UID}`);
    if (c.securityContext?.readOnlyRootFilesystem !== true) problem(where, "the root filesystem is writable (heave writes nothing)");
    if (c.securityContext?.allowPrivilegeEscalation !== false) problem(where, "allowPrivilegeEscalation is not false");
    const threads = Number((c.env ?? []).find((e) => e.name === "HEAVE_THREADS")?.value ?? 8);
    if (!(threads >= 16)) problem(where, `HEAVE_THREADS ${threads}: fewer threads than the keep-alive connections proxies hold`);
    const sleep = c.lifecycle?.preStop?.exec?.command;
    const preStop = Array.isArray(sleep) && sleep[0] === "sleep" ? Number(sleep[1]) : 0;
    const grace = pod.terminationGracePeriodSeconds ?? 30;
    if (!(grace > preStop + HEAVE_DRAIN_BOUND_S)) {
      problem(where, `terminationGracePeriodSeconds ${grace} does not cover preStop ${preStop} s + drain ${HEAVE_DRAIN_BOUND_S} s`);
    }
  }
}

// --- Service ---------------------------------------------------------------------------------------
const svc = one("Service");
if (svc && dep) {
  const { where, obj } = svc;
  if (!matches(obj.spec.selector, podLabels)) problem(where, "the selector does not select the Deployment's pods");
  const c = dep.obj.spec.template.spec.containers.find((x) => x.name === "heave");
  const names = new Set((c?.ports ?? []).map((p) => p.name));
  const numbers = new Set((c?.ports ?? []).map((p) => p.containerPort));
  for (const p of obj.spec.ports) {
    const t = p.targetPort ?? p.port;
    if (!(names.has(t) || numbers.has(t))) problem(where, `targetPort ${t} is no port of the heave container`);
  }
}

// --- HorizontalPodAutoscaler -------------------------------------------------------------------------
const hpa = one("HorizontalPodAutoscaler");
if (hpa && dep) {
  const { where, obj } = hpa;
  const ref = obj.spec.scaleTargetRef;
  if (ref.apiVersion !== "apps/v1" || ref.kind !== "Deployment" || ref.name !== dep.obj.metadata.name) {
    problem(where, `scaleTargetRef ${ref.apiVersion} ${ref.kind}/${ref.name} is not the Deployment ${dep.obj.metadata.name}`);
  }
  const cpu = (obj.spec.metrics ?? []).find((m) => m.type === "Resource" && m.resource?.name === "cpu");
  if (!cpu || cpu.resource.target.type !== "Utilization" || !(cpu.resource.target.averageUtilization > 0)) {
    problem(where, "no CPU utilization target");
  }
  const min = obj.spec.minReplicas ?? 1;
  if (min < 2) problem(where, `minReplicas ${min}: one replica is a single point of failure`);
  if (!(obj.spec.maxReplicas > min)) problem(where, "maxReplicas leaves no room to scale out");
  const c = dep.obj.spec.template.spec.containers.find((x) => x.name === "heave");
  if (!c?.resources?.requests?.cpu) problem(where, "CPU utilization needs the container's CPU request");
}

// --- PodDisruptionBudget -----------------------------------------------------------------------------
const pdb = one("PodDisruptionBudget");
if (pdb && dep) {
  const { where, obj } = pdb;
  if (!matches(obj.spec.selector?.matchLabels, podLabels)) problem(where, "the selector does not select the Deployment's pods");
  const min = hpa?.obj.spec.minReplicas ?? 1;
  if (typeof obj.spec.minAvailable === "number" && obj.spec.minAvailable >= min) {
    problem(where, `minAvailable ${obj.spec.minAvailable} blocks every drain at ${min} replicas`);
  }
}

// --- kustomization: lists every manifest, and only existing ones --------------------------------------
if (!kustomization) problem(dir, "no kustomization.yaml");
else {
  const listed = new Set(kustomization.obj.resources ?? []);
  for (const f of new Set(objects.map((o) => o.file))) if (!listed.has(f)) problem(kustomization.file, `does not list ${f}`);
  for (const f of listed) if (!fs.existsSync(path.join(dir, f))) problem(kustomization.file, `lists ${f}, which does not exist`);
}

if (problems.length) {
  for (const p of problems) console.error(`k8s: ${p}`);
  process.exit(1);
}
ok.push("probes, resources, selectors, autoscaler, disruption budget and kustomization consistent");
for (const line of ok) console.log(`k8s: ${line}`);
