# kubectl apply -k docker/k8s
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
# images:
#   - name: localhost/heave
#     newName: <your registry>/heave
#     newTag: "0.1.0"
