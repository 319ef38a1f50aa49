# Node drains and upgrades keep at least one replica serving.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: heave
  labels:
    app.kubernetes.io/name: heave
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: heave
