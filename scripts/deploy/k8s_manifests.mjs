// The manifests of a directory, parsed and checked against the Kubernetes API schema of their kind
// (kubernetes-models); shared by validate_k8s.mjs and validate_k8s_montecarlo.mjs.
//   models:  { "<apiVersion>/<kind>": Model } of the kinds the directory may hold
//   problem: (where, what) => void, called for every YAML error, unknown kind and schema error
// Returns { objects: [{ file, where, obj }], kustomization: { file, obj } | null } (the
// Kustomization is not validated against a schema: kubernetes-models has none).
import fs from "node:fs";
import path from "node:path";
import { parseAllDocuments } from "yaml";

export function loadManifests(dir, models, problem) {
  const objects = [];
  let kustomization = null;
  for (const file of fs.readdirSync(dir).filter((f) => /\.ya?ml$/.test(f)).sort()) {
    for (const doc of parseAllDocuments(fs.readFileSync(path.join(dir, file), "utf8"))) {
      if (doc.errors.length) {
        problem(file, `YAML: ${doc.errors.map((e) => e.message).join("; ")}`);
        continue;
      }
      const obj = doc.toJS();
      if (obj === null) continue;
      if (obj.kind === "Kustomization") {
        kustomization = { file, obj };
        continue;
      }
      const where = `${file} ${obj.kind}/${obj.metadata?.name}`;
      const Model = models[`${obj.apiVersion}/${obj.kind}`];
      if (!Model) {
        problem(where, `no schema here for ${obj.apiVersion} ${obj.kind}`);
        continue;
      }
      try {
        new Model(obj).validate();
      } catch (e) {
        problem(where, `schema: ${e.message}`);
        continue;
      }
      objects.push({ file, where, obj });
    }
  }
  return { objects, kustomization };
}
