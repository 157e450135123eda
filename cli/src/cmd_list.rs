//! `rhea list`: every registered plugin, its parameters and defaults.

use anyhow::Result;
use rhea_core::registry::{self, PluginKind};

/// Arguments of `rhea list`.
#[derive(clap::Args)]
pub struct ListArgs {
    /// Only this kind: agent, seeder, operator or evaluator.
    #[arg(long, value_name = "KIND")]
    pub kind: Option<String>,
}

/// Prints the registry.
pub fn run(args: &ListArgs) -> Result<()> {
    let kinds = [PluginKind::Agent, PluginKind::Seeder, PluginKind::Operator, PluginKind::Evaluator];
    if let Some(k) = args.kind.as_deref().filter(|k| !kinds.iter().any(|x| x.noun() == *k)) {
        anyhow::bail!("unknown kind `{k}`; kinds: agent, seeder, operator, evaluator");
    }
    let all = registry::descriptors();
    for kind in kinds {
        if args.kind.as_deref().is_some_and(|k| k != kind.noun()) {
            continue;
        }
        println!("{}s:", kind.noun());
        for d in all.iter().filter(|d| d.kind() == kind) {
            println!("  {:<22} {}", d.name, d.summary);
            for p in d.params {
                println!("      {:<18} = {:<10} {}", p.name, p.default.to_string(), p.doc);
            }
        }
    }
    Ok(())
}
