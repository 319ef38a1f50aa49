# Where the shards write their partial results and the merge reads them: shared by pods that may run
# on different nodes, hence ReadWriteMany (an NFS, CephFS or cloud file-share storage class).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: heave-montecarlo-results
  labels:
    app.kubernetes.io/name: heave
    app.kubernetes.io/component: montecarlo
spec:
  accessModes:
    - ReadWriteMany
  resources:
    requests:
      storage: 1Gi
