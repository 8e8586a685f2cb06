package volvis.app;

import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.nio.charset.Charset;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The entry point: no arguments open the window; subcommands render without one. */
@Command(name = "volvis", mixinStandardHelpOptions = true, version = "VolVis " + volvis.Version.NUMBER,
        description = "A volume ray-caster for CT, MRI and simulation volumes.",
        subcommands = {ViewCommand.class, InfoCommand.class, RenderCommand.class, BenchCommand.class,
            GenerateCommand.class, FigureCommand.class})
public final class Main implements Runnable {
    public static void main(String[] args) {
        if (args.length == 0) {
            ViewCommand.open(null);
            return;
        }
        // a file given without a command opens it, as a double click on a file does
        java.nio.file.Path lone = lonePath(args);
        if (lone != null && volvis.io.VolumeIO.mayOpen(lone)) {
            ViewCommand.open(lone);
            return;
        }
        int code = run(args, new PrintWriter(new OutputStreamWriter(System.out, Charset.defaultCharset()), true),
                new PrintWriter(new OutputStreamWriter(System.err, Charset.defaultCharset()), true));
        if (code != 0 || !ViewCommand.windowOpen()) {
            System.exit(code);
        }
    }

    /** Runs a command line with these streams and returns the exit status (0, 1 for failures, 2 for bad arguments). */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cl = new CommandLine(new Main());
        cl.setOut(out);
        cl.setErr(err);
        cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            if (ex instanceof RenderOptions.UsageException) {
                // a bad argument found once the file is open (a field or a step it does not have)
                commandLine.getErr().println("volvis: " + ex.getMessage());
                return 2;
            }
            commandLine.getErr().println("volvis: " + Errors.oneLine(ex));
            return 1;
        });
        cl.setParameterExceptionHandler((ex, args1) -> {
            CommandLine c = ex.getCommandLine();
            // one line, as every error: the top-level command is "volvis" itself, so its help, not "volvis volvis"'s
            String name = c.getParent() == null ? "volvis" : "volvis " + c.getCommandName();
            c.getErr().println("volvis: " + ex.getMessage() + " (see '" + name + " --help'"
                    + (c.getParent() == null ? "; to open a file: volvis view FILE" : "") + ")");
            return 2;
        });
        java.nio.file.Path lone = lonePath(args);
        // only what looks like a file's name: another lone word is an unknown command, which picocli says
        if (lone != null && (args[0].contains("/") || args[0].contains(".")) && !volvis.io.VolumeIO.mayOpen(lone)) {
            // a file to open that is not there (nor a glob of numbered files): said as any command says it, not as an
            // unknown command
            err.println("volvis: " + args[0] + ": no such file");
            return 1;
        }
        try {
            return cl.execute(args);
        } catch (OutOfMemoryError e) {
            err.println("volvis: out of memory (raise -Xmx): " + e.getMessage());
            return 1;
        }
    }

    /**
     * The one argument as a file to open, where it is the only one and neither an option nor a command; null otherwise,
     * or where it cannot be a path on this system (a NUL character).
     */
    private static java.nio.file.Path lonePath(String[] args) {
        if (args.length != 1 || args[0].startsWith("-") || isCommand(args[0])) {
            return null;
        }
        try {
            return java.nio.file.Path.of(args[0]);
        } catch (java.nio.file.InvalidPathException e) {
            return null;
        }
    }

    private static boolean isCommand(String s) {
        return new CommandLine(new Main()).getSubcommands().containsKey(s);
    }

    @Override
    public void run() {
        ViewCommand.open(null);
    }
}
