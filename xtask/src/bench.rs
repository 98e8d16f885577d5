pub fn cmd(_a: &[String]) -> crate::util::Result { Err("not yet".into()) }
