# The merge step, applied once job/heave-montecarlo is complete (kustomization.yaml): the partials in
# any order give the campaign's answer, written to the volume and to the pod's log.
apiVersion: batch/v1
kind: Job
metadata:
  name: heave-montecarlo-merge
  labels:
    app.kubernetes.io/name: heave
    app.kubernetes.io/component: montecarlo-merge
spec:
  completions: 1
  backoffLimit: 2
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app.kubernetes.io/name: heave
        app.kubernetes.io/component: montecarlo-merge
    spec:
      restartPolicy: Never
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: merge
          image: localhost/heave:latest
          imagePullPolicy: IfNotPresent
          command:
            - /bin/sh
            - -c
            - heave montecarlo-merge /results/part-*.json > /results/result.json && cat /results/result.json
          resources:
            requests:
              cpu: 500m
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: heave-montecarlo-results
