// ssi-derive --model: derives each model file in a child process of its
// own, so that a model's generated text never depends on which other models
// ran first (GiNaC numbers symbols in creation order, and its term order
// follows those numbers).  Every model is parsed, derived and emitted
// before anything is written: a bad model file writes nothing.
#include "emit_model.h"
#include "run_models.h"

#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <sys/wait.h>
#include <unistd.h>

namespace ssi {

void write_text(const std::string &path, const std::string &text);

namespace {

// The child: status byte ('O' ok, 'E' bad model file, 'X' internal error)
// then the record or the message.
[[noreturn]] void child(const std::string &file, int fd) {
    std::string out;
    int code = 0;
    try {
        ModelDecl d = parse_model_file(file);
        ReducedModel r = reduce_model(d);
        out = "O" + serialize(emit_model_text(r));
    } catch (const ModelError &e) {
        out = std::string("E") + e.what();
        code = 2;
    } catch (const std::exception &e) {
        out = std::string("X") + file + ": " + e.what();
        code = 1;
    }
    const char *p = out.data();
    size_t n = out.size();
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w <= 0) _exit(1);
        p += w;
        n -= static_cast<size_t>(w);
    }
    ::close(fd);
    _exit(code);
}

// Runs the child for one file and returns its reply.
std::string derive_in_child(const std::string &file) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    std::cout.flush();
    std::cerr.flush();
    pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        ::close(fds[0]);
        child(file, fds[1]);
    }
    ::close(fds[1]);
    std::string reply;
    char buf[65536];
    for (;;) {
        ssize_t r = ::read(fds[0], buf, sizeof buf);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        reply.append(buf, static_cast<size_t>(r));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (reply.empty())
        throw std::runtime_error(file + ": the derivation process ended without a result"
                                 + std::string(WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")" : ""));
    return reply;
}

} // namespace

int run_models(const std::vector<std::string> &files, const std::string &out) {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<ModelText> ms;
    for (const std::string &f : files) {
        std::string reply;
        try {
            reply = derive_in_child(f);
        } catch (const std::exception &e) {
            std::cerr << "ssi-derive: " << e.what() << "\n";
            return 1;
        }
        if (reply[0] == 'E') {
            std::cerr << reply.substr(1) << "\n";
            return 2;
        }
        if (reply[0] != 'O') {
            std::cerr << "ssi-derive: " << reply.substr(1) << "\n";
            return 1;
        }
        ms.push_back(deserialize(reply.substr(1)));
    }
    try {
        EmitStats st;
        auto texts = assemble_models(ms, st);
        std::filesystem::create_directories(out);
        for (auto &f : texts) write_text(out + "/" + f.first, f.second);
        std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
        std::cout << "ssi-derive: " << files.size() << " model file(s) in " << dt.count()
                  << " s; operations " << st.before.total() << " -> " << st.after.total()
                  << " after CSE\n";
    } catch (const std::exception &e) {
        std::cerr << "ssi-derive: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace ssi
