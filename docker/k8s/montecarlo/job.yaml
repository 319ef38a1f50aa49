# The campaign's shards: an Indexed Job whose pod i (JOB_COMPLETION_INDEX, 0 .. completions - 1)
# computes shard i of HEAVE_SHARDS (the contiguous runs floor(i N / K) .. floor((i + 1) N / K) - 1) and
# writes its partial result to the shared volume; merge-job.yaml combines them. A failed pod is replaced
# by a pod of the same index (backoffLimit counts the failures of all indexes together); its partial is
# written under a temporary name and renamed, so the merge never reads half a file. Five shards: each
# of campaign.json's 10 000 runs / 5 must pass the Monte-Carlo cost bound on its own (README, "Simulation";
# scripts/test_montecarlo_shards.sh runs this campaign with this count).
apiVersion: batch/v1
kind: Job
metadata:
  name: heave-montecarlo
  labels:
    app.kubernetes.io/name: heave
    app.kubernetes.io/component: montecarlo
spec:
  completionMode: Indexed
  completions: 5
  parallelism: 5
  backoffLimit: 8
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app.kubernetes.io/name: heave
        app.kubernetes.io/component: montecarlo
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
        - name: shard
          image: localhost/heave:latest
          imagePullPolicy: IfNotPresent
          env:
            - name: HEAVE_SHARDS
              value: "5"
          command:
            - /bin/sh
            - -c
            - >-
              heave montecarlo /campaign/campaign.json --shard "${JOB_COMPLETION_INDEX}/${HEAVE_SHARDS}"
              > "/results/part-${JOB_COMPLETION_INDEX}.json.tmp"
              && mv "/results/part-${JOB_COMPLETION_INDEX}.json.tmp" "/results/part-${JOB_COMPLETION_INDEX}.json"
          resources:
            requests:
              cpu: "2"
              memory: 256Mi
            limits:
              cpu: "2"
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: campaign
              mountPath: /campaign
              readOnly: true
            - name: results
              mountPath: /results
      volumes:
        - name: campaign
          configMap:
            name: heave-montecarlo-campaign
        - name: results
          persistentVolumeClaim:
            claimName: heave-montecarlo-results
