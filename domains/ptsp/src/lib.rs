//! The Physical Travelling Salesman Problem domain (work in progress: see the PTSP issue).
#![deny(missing_docs)]
