apiVersion: v1
kind: Service
metadata:
  name: heave
  labels:
    app.kubernetes.io/name: heave
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: heave
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
