//! One request, one response: the Host check (DNS rebinding), GET and HEAD only, the
//! path checks, the precompressed sibling the client accepts, and the headers.

use std::fs::File;
use std::io;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{ready, Context, Poll};

use bytes::{Bytes, BytesMut};
use http::header::{self, HeaderValue};
use http::{Method, Request, Response, StatusCode};
use http_body_util::{Either, Full};
use hyper::body::{Body, Frame, SizeHint};
use tokio::io::{AsyncReadExt, Take};

use crate::headers::{content_type, SECURITY_HEADERS};
use crate::negotiate::{self, Encoding};
use crate::paths::{self, Refusal};
use crate::site::Site;

/// The body of a response: a short text, or a file read in chunks.
pub type ResponseBody = Either<Full<Bytes>, FileBody>;

/// The answer to one request.
pub async fn respond<B>(site: Arc<Site>, request: Request<B>) -> Response<ResponseBody> {
    let host = request.headers().get(header::HOST).and_then(|h| h.to_str().ok());
    let authority = request.uri().authority().map(|a| a.as_str());
    if !host.is_some_and(|h| site.answers_to(h)) || authority.is_some_and(|a| !site.answers_to(a)) {
        return text(
            &site,
            StatusCode::MISDIRECTED_REQUEST,
            "this server answers only to 127.0.0.1, localhost and [::1] at its port",
        );
    }
    let head = match *request.method() {
        Method::GET => false,
        Method::HEAD => true,
        _ => {
            let mut response = text(&site, StatusCode::METHOD_NOT_ALLOWED, "only GET and HEAD");
            response.headers_mut().insert(header::ALLOW, HeaderValue::from_static("GET, HEAD"));
            return response;
        }
    };
    let rel = match paths::relative_path(request.uri().path(), &site.mount, &site.allow) {
        Ok(rel) => rel,
        Err(refusal) => return refused(&site, refusal),
    };
    let accept = request.headers().get(header::ACCEPT_ENCODING).and_then(|h| h.to_str().ok()).map(String::from);
    let opening = Arc::clone(&site);
    let opened = tokio::task::spawn_blocking(move || open(&opening, &rel, accept.as_deref())).await;
    match opened {
        Ok(Ok(file)) => file_response(file, head),
        Ok(Err(refusal)) => refused(&site, refusal),
        Err(_) => refused(&site, Refusal::Busy),
    }
}

/// A file opened for a response.
struct Opened {
    file: File,
    len: u64,
    content_type: String,
    encoding: Option<Encoding>,
    has_siblings: bool,
    csp: HeaderValue,
}

/// Finds the real file of `rel` and opens it, or the precompressed sibling that
/// `accept_encoding` allows.
fn open(site: &Site, rel: &str, accept_encoding: Option<&str>) -> Result<Opened, Refusal> {
    let found = paths::resolve(&site.root, rel, &site.allow)?;
    let siblings: Vec<(Encoding, std::path::PathBuf)> =
        Encoding::ALL.into_iter().filter_map(|e| paths::sibling(&found.path, e.suffix()).map(|p| (e, p))).collect();
    let available: Vec<Encoding> = siblings.iter().map(|(e, _)| *e).collect();
    let encoding = negotiate::choose(accept_encoding, &available);
    let path = siblings.iter().find(|(e, _)| Some(*e) == encoding).map_or(&found.path, |(_, p)| p);
    let file = File::open(path).map_err(|e| paths::refusal_of(&e))?;
    let meta = file.metadata().map_err(|e| paths::refusal_of(&e))?;
    if !meta.is_file() {
        return Err(Refusal::NotFound);
    }
    Ok(Opened {
        file,
        len: meta.len(),
        content_type: content_type(&found.path),
        encoding,
        has_siblings: !siblings.is_empty(),
        csp: site.csp_for(&found.rel).clone(),
    })
}

fn file_response(opened: Opened, head: bool) -> Response<ResponseBody> {
    let body = if head {
        Either::Left(Full::new(Bytes::new()))
    } else {
        Either::Right(FileBody::new(tokio::fs::File::from_std(opened.file), opened.len))
    };
    let mut response = Response::new(body);
    let headers = response.headers_mut();
    common_headers(headers, opened.csp);
    headers.insert(header::CONTENT_TYPE, header_value(&opened.content_type));
    headers.insert(header::CONTENT_LENGTH, HeaderValue::from(opened.len));
    if let Some(encoding) = opened.encoding {
        headers.insert(header::CONTENT_ENCODING, HeaderValue::from_static(encoding.token()));
    }
    if opened.has_siblings {
        headers.insert(header::VARY, HeaderValue::from_static("Accept-Encoding"));
    }
    response
}

/// A content type as a header value (mime_guess's names always are one).
fn header_value(text: &str) -> HeaderValue {
    HeaderValue::from_str(text).unwrap_or(HeaderValue::from_static("application/octet-stream"))
}

fn refused(site: &Site, refusal: Refusal) -> Response<ResponseBody> {
    match refusal {
        Refusal::BadRequest(why) => text(site, StatusCode::BAD_REQUEST, why),
        Refusal::NotFound => text(site, StatusCode::NOT_FOUND, "not found"),
        Refusal::Busy => text(site, StatusCode::SERVICE_UNAVAILABLE, "the server is out of file descriptors; retry"),
    }
}

/// A short plain-text answer with the common headers.
fn text(site: &Site, status: StatusCode, message: &str) -> Response<ResponseBody> {
    let mut response = Response::new(Either::Left(Full::new(Bytes::from(format!("{message}\n")))));
    *response.status_mut() = status;
    common_headers(response.headers_mut(), site.page_csp().clone());
    response.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static("text/plain; charset=utf-8"));
    response
}

fn common_headers(headers: &mut http::HeaderMap, csp: HeaderValue) {
    headers.insert(header::CONTENT_SECURITY_POLICY, csp);
    headers.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    for (name, value) in SECURITY_HEADERS {
        headers.insert(name, HeaderValue::from_static(value));
    }
}

/// Bytes read per chunk of a file body.
const CHUNK_BYTES: usize = 128 * 1024;

/// A file's bytes as a response body, read in chunks of 128 KiB as the connection
/// takes them, so a slow reader holds one chunk, not the file.
pub struct FileBody {
    file: Take<tokio::fs::File>,
    remaining: u64,
    buf: BytesMut,
}

impl FileBody {
    fn new(file: tokio::fs::File, len: u64) -> Self {
        FileBody { file: file.take(len), remaining: len, buf: BytesMut::new() }
    }
}

impl Body for FileBody {
    type Data = Bytes;
    type Error = io::Error;

    fn poll_frame(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Option<Result<Frame<Bytes>, io::Error>>> {
        let this = &mut *self;
        if this.remaining == 0 {
            return Poll::Ready(None);
        }
        this.buf.reserve(CHUNK_BYTES);
        match ready!(tokio_util::io::poll_read_buf(Pin::new(&mut this.file), cx, &mut this.buf)) {
            Ok(0) => Poll::Ready(Some(Err(io::Error::new(io::ErrorKind::UnexpectedEof, "the file shrank")))),
            Ok(n) => {
                this.remaining -= n as u64;
                Poll::Ready(Some(Ok(Frame::data(this.buf.split().freeze()))))
            }
            Err(e) => Poll::Ready(Some(Err(e))),
        }
    }

    fn is_end_stream(&self) -> bool {
        self.remaining == 0
    }

    fn size_hint(&self) -> SizeHint {
        SizeHint::with_exact(self.remaining)
    }
}
