# sphd, the gRPC simulation service, is built here once it lands (issue: sphd and sphctl).
