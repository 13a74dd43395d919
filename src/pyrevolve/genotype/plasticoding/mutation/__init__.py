"""Revolve's ``plasticoding.mutation`` package: `mutation.MutationConfig` and
`standard_mutation.standard_mutation`."""
