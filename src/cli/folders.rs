//! Making the folders a command writes into.

use super::error::{CliError, CliResult};

/// Makes `folder` (and its parents) if given.
pub fn create_folder(folder: Option<&std::path::Path>) -> CliResult {
    if let Some(folder) = folder
        && let Err(e) = std::fs::create_dir_all(folder)
    {
        let message = format!("{}: cannot create the folder: {e}", folder.display());
        return Err(CliError::Failed(message));
    }
    Ok(())
}
