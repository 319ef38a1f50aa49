# Scales the stateless Deployment on CPU (the planner is pure computation): 2 replicas at least,
# for availability, up to 10.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: heave
  labels:
    app.kubernetes.io/name: heave
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: heave
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 60
