//! env_logger behind a bridge that hides the progress bar while a log line is written, so the
//! two never cut through each other. `-v` shows this crate's debug log (full error traces).
use indicatif::ProgressBar;
use std::sync::Mutex;

static BAR: Mutex<Option<ProgressBar>> = Mutex::new(None);

struct BarLogger {
    inner: env_logger::Logger,
}

impl log::Log for BarLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        self.inner.enabled(metadata)
    }

    fn log(&self, record: &log::Record) {
        if !self.inner.matches(record) {
            return;
        }
        let bar = BAR.lock().ok().and_then(|b| b.clone());
        match bar {
            Some(bar) => bar.suspend(|| self.inner.log(record)),
            None => self.inner.log(record),
        }
    }

    fn flush(&self) {
        self.inner.flush();
    }
}

/// Installs the logger; `RUST_LOG` wins over `verbose` when set. Plain runs print a line as
/// `warning: …` / `error: …`, the format of the CLI's own error lines ([`error_line`]);
/// timestamps and module paths only with `-v` or `RUST_LOG`.
pub fn init(verbose: u8) {
    let default = match verbose {
        0 => "warn",
        1 => "warn,smush_viewer=debug",
        _ => "debug",
    };
    let mut builder =
        env_logger::Builder::from_env(env_logger::Env::default().default_filter_or(default));
    if verbose == 0 && std::env::var_os("RUST_LOG").is_none() {
        builder.format(|buf, record| {
            use std::io::Write;
            let level = match record.level() {
                log::Level::Error => "error",
                log::Level::Warn => "warning",
                log::Level::Info => "info",
                log::Level::Debug => "debug",
                log::Level::Trace => "trace",
            };
            writeln!(buf, "{level}: {}", record.args())
        });
    }
    let logger = builder.build();
    let max = logger.filter();
    if log::set_boxed_logger(Box::new(BarLogger { inner: logger })).is_ok() {
        log::set_max_level(max);
    }
}

/// The bar log lines must suspend (`None` when it is finished).
pub fn set_bar(bar: Option<ProgressBar>) {
    if let Ok(mut b) = BAR.lock() {
        *b = bar;
    }
}

/// Prints an error line to stderr without cutting the progress bar.
pub fn error_line(msg: &str) {
    let bar = BAR.lock().ok().and_then(|b| b.clone());
    match bar {
        Some(bar) => bar.suspend(|| eprintln!("error: {msg}")),
        None => eprintln!("error: {msg}"),
    }
}
