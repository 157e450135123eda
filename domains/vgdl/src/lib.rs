//! A GVGAI-compatible VGDL engine (work in progress: see the VGDL issue).
#![deny(missing_docs)]
