# A sharded Monte-Carlo campaign as a Kubernetes Indexed Job (docs/simulation.md 8.3, README):
#   kubectl apply -k docker/k8s/montecarlo            # the request, the results volume, the 5 shards
#   kubectl wait --for=condition=complete --timeout=1h job/heave-montecarlo
#   kubectl apply -f docker/k8s/montecarlo/merge-job.yaml
#   kubectl wait --for=condition=complete job/heave-montecarlo-merge && kubectl logs job/heave-montecarlo-merge
# Put the campaign in campaign.json (a POST /api/v1/montecarlo body without "shard"); the shard count
# is the Job's completions, which HEAVE_SHARDS repeats for the command (checked by validate_k8s_montecarlo.mjs).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - results-pvc.yaml
  - job.yaml
configMapGenerator:
  - name: heave-montecarlo-campaign
    files:
      - campaign.json
generatorOptions:
  disableNameSuffixHash: true
